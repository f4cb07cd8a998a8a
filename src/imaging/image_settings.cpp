// ImageSettings -> ImagePipelineOptions (see image_settings.hpp).
#include "imaging/image_settings.hpp"

#include <fmt/core.h>

#include <climits>
#include <cmath>
#include <functional>

#include "imaging/image_pipeline.hpp"
#include "imaging/pipeline_presets.hpp"

namespace demdfn {

void parse_threshold(const std::string& text, BinariseOptions& b) {
  if (text == "otsu") {
    b.method = ThresholdMethod::otsu;
    return;
  }
  if (text == "adaptive") {
    b.method = ThresholdMethod::adaptive;
    return;
  }
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw Error(
        fmt::format("threshold '{}': expected otsu, adaptive or a grey level 0..255", text));
  b.method = ThresholdMethod::fixed;
  b.value = v;
}

namespace {

int to_int(std::int64_t v, const char* what) {
  if (v < INT_MIN || v > INT_MAX)
    throw Error(fmt::format("{} {} px: expected at most {} in magnitude", what, v, INT_MAX));
  return static_cast<int>(v);
}

// Every setting: its key and how it changes the options (throwing for a value that cannot be
// represented). The list order is the pipeline's, the order of the checks.
struct Setting {
  const char* key;
  std::function<bool(const ImageSettings&, ImagePipelineOptions&)> apply;  // false: unset
};

template <class T, class F>
Setting setting(const char* key, std::optional<T> ImageSettings::*member, F set) {
  return {key, [member, set](const ImageSettings& s, ImagePipelineOptions& o) {
            if (!(s.*member)) return false;
            set(*(s.*member), o);
            return true;
          }};
}

const std::vector<Setting>& settings_in_order() {
  using S = ImageSettings;
  using O = ImagePipelineOptions;
  static const std::vector<Setting> list = {
      setting("grey", &S::grey,
              [](const std::string& v, O& o) { o.grey.mode = parse_grey_mode(v); }),
      setting("stretch", &S::stretch, [](bool v, O& o) { o.grey.stretch = v; }),
      setting(
          "fractures", &S::fractures,
          [](const std::string& v, O& o) { o.binarise.fractures = parse_fracture_polarity(v); }),
      setting("smooth", &S::smooth, [](double v, O& o) { o.binarise.smooth = v; }),
      setting("background_median", &S::background_median,
              [](std::int64_t v, O& o) {
                o.binarise.background_median = to_int(v, "background median kernel");
              }),
      setting("threshold", &S::threshold,
              [](const std::string& v, O& o) { parse_threshold(v, o.binarise); }),
      setting("adaptive_block", &S::adaptive_block,
              [](std::int64_t v, O& o) {
                o.binarise.adaptive_block = to_int(v, "adaptive threshold block");
              }),
      setting("adaptive_offset", &S::adaptive_offset,
              [](double v, O& o) { o.binarise.adaptive_offset = v; }),
      setting("ridge", &S::ridge, [](double v, O& o) { o.binarise.ridge = v; }),
      setting("close", &S::close,
              [](std::int64_t v, O& o) { o.clean.close = to_int(v, "closing kernel"); }),
      setting("fill_holes", &S::fill_holes,
              [](std::int64_t v, O& o) { o.clean.fill_holes = to_int(v, "hole filling"); }),
      setting("max_width", &S::max_width,
              [](std::int64_t v, O& o) { o.clean.max_width = to_int(v, "maximum width"); }),
      setting("min_component", &S::min_component,
              [](std::int64_t v, O& o) { o.clean.min_component = to_int(v, "minimum component"); }),
      setting("thinning", &S::thinning,
              [](const std::string& v, O& o) { o.thinning = parse_thinning_method(v); }),
      setting("spur", &S::spur, [](double v, O& o) { o.graph.spur = v; }),
      setting("junction_merge", &S::junction_merge,
              [](double v, O& o) { o.graph.junction_merge = v; }),
      setting("bridge", &S::bridge, [](double v, O& o) { o.graph.bridge_gap = v; }),
      setting("join", &S::join, [](bool v, O& o) { o.traces.join = v; }),
      setting("join_angle", &S::join_angle, [](double v, O& o) { o.traces.join_angle_deg = v; }),
      setting("tolerance", &S::tolerance, [](double v, O& o) { o.traces.tolerance = v; }),
      setting("min_length", &S::min_length, [](double v, O& o) { o.min_length = v; }),
      setting("crop", &S::crop,
              [](const std::array<double, 4>& c, O& o) {
                if (o.region.kind == ImageRegion::Kind::disc)
                  throw Error("give either crop or disc, not both");
                o.region = ImageRegion::rectangle(c[0], c[1], c[2], c[3]);
                if (!(c[2] > c[0]) || !(c[3] > c[1]))  // inside the image: checked with the image
                  throw Error(fmt::format(
                      "crop rectangle ({}, {}) - ({}, {}): expected x0 < x1 and y0 < y1", c[0],
                      c[1], c[2], c[3]));
              }),
      setting("disc", &S::disc,
              [](const std::array<double, 3>& d, O& o) {
                if (o.region.kind == ImageRegion::Kind::rectangle)
                  throw Error("give either crop or disc, not both");
                if (!(d[2] > 0.0))
                  throw Error(fmt::format("disc radius {} px: expected > 0", d[2]));
                o.region = ImageRegion::disc(d[0], d[1], d[2]);
              }),
      setting("pixel_size", &S::pixel_size, [](double v, O& o) { o.scale.pixel_size = v; }),
      setting("width", &S::width, [](double v, O& o) { o.scale.image_width = v; }),
      setting("offset", &S::offset, [](Vec2 v, O& o) { o.scale.offset = v; }),
  };
  return list;
}

}  // namespace

ImagePipelineOptions image_pipeline_options(const ImageSettings& settings, int width, int height) {
  ImagePipelineOptions o;
  if (settings.preset) {
    try {
      o = preset_options(parse_image_kind(*settings.preset), width, height);
    } catch (const Error& e) {
      throw ImageSettingError("preset", e.what());
    }
  }
  for (const Setting& s : settings_in_order()) {
    try {
      if (s.apply(settings, o)) o.validate();
    } catch (const ImageSettingError&) {
      throw;
    } catch (const Error& e) {
      throw ImageSettingError(s.key, e.what());
    }
  }
  return o;
}

void check_image_settings(const ImageSettings& settings) {
  (void)image_pipeline_options(settings);
}

}  // namespace demdfn
