// [[dfn]] kind = "image" through the image pipeline (see image_dfn_source.hpp).
#include "imaging/image_dfn_source.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/image_settings.hpp"

namespace demdfn {

void fit_region_to_sample(ImagePipelineOptions& o, int width, int height, const Domain& sample) {
  if (o.region.kind == ImageRegion::Kind::whole && sample.shape == Domain::Shape::circle)
    o.region = ImageRegion::disc(0.5 * width, 0.5 * height, 0.5 * std::min(width, height));
  const Domain px = o.region.pixel_domain(width, height);
  const Box r = px.bounds();
  const Box b = sample.bounds();
  const double wr = r.x1 - r.x0, hr = r.y1 - r.y0;
  const double ws = b.x1 - b.x0, hs = b.y1 - b.y0;
  const double s = std::min(ws / wr, hs / hr);
  o.scale.pixel_size = s;
  // The pipeline puts the region's bounding box at [0, wr s] x [0, hr s]; centre it.
  o.scale.offset = o.scale.offset + Vec2{b.x0 + 0.5 * (ws - wr * s), b.y0 + 0.5 * (hs - hr * s)};
}

ImageDfnEntry extract_image_entry(const DfnImageSource& source, const Domain& sample) {
  ImageDfnEntry e;
  check_image_settings(source.settings);  // setting errors before reading a large file
  try {
    e.image = read_image(source.path);
  } catch (const Error& err) {
    throw ImageSettingError("path", err.what());
  }
  e.options = image_pipeline_options(source.settings, e.image.width, e.image.height);
  e.options.keep_stages = source.pictures;
  const auto region_key = [&] { return source.settings.disc ? "disc" : "crop"; };
  try {
    e.options.region.validate(e.image.width, e.image.height);
  } catch (const Error& err) {
    throw ImageSettingError(region_key(), err.what());
  }
  if (source.fit) fit_region_to_sample(e.options, e.image.width, e.image.height, sample);
  e.result = extract_fractures(e.image, e.options);
  return e;
}

}  // namespace demdfn
