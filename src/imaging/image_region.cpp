// Regions of an image, scale and placement (see image_region.hpp).
#include "imaging/image_region.hpp"

#include <fmt/core.h>

#include <cmath>

#include "core/error.hpp"

namespace demdfn {

ImageRegion ImageRegion::rectangle(double x0, double y0, double x1, double y1) {
  ImageRegion r;
  r.kind = Kind::rectangle;
  r.x0 = x0;
  r.y0 = y0;
  r.x1 = x1;
  r.y1 = y1;
  return r;
}

ImageRegion ImageRegion::disc(double cx, double cy, double radius) {
  ImageRegion r;
  r.kind = Kind::disc;
  r.cx = cx;
  r.cy = cy;
  r.r = radius;
  return r;
}

void ImageRegion::validate(int width, int height) const {
  const double w = width, h = height;
  if (kind == Kind::rectangle) {
    if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1)))
      throw Error("crop rectangle: corners must be finite numbers");
    if (!(x1 > x0) || !(y1 > y0))
      throw Error(fmt::format("crop rectangle ({}, {}) - ({}, {}): expected x0 < x1 and y0 < y1",
                              x0, y0, x1, y1));
    if (x0 < 0.0 || y0 < 0.0 || x1 > w || y1 > h)
      throw Error(fmt::format("crop rectangle ({}, {}) - ({}, {}) px: not inside the {} x {} image",
                              x0, y0, x1, y1, width, height));
  } else if (kind == Kind::disc) {
    if (!(std::isfinite(cx) && std::isfinite(cy) && std::isfinite(r)))
      throw Error("disc: centre and radius must be finite numbers");
    if (!(r > 0.0)) throw Error(fmt::format("disc radius {} px: expected > 0", r));
    if (cx - r < 0.0 || cy - r < 0.0 || cx + r > w || cy + r > h)
      throw Error(fmt::format("disc centre ({}, {}) radius {} px: not inside the {} x {} image", cx,
                              cy, r, width, height));
  }
}

Domain ImageRegion::pixel_domain(int width, int height) const {
  switch (kind) {
    case Kind::rectangle:
      return Domain::rectangle(x0, y0, x1, y1);
    case Kind::disc:
      return Domain::circle({cx, cy}, r);
    case Kind::whole:
      break;
  }
  return Domain::rectangle(0.0, 0.0, width, height);
}

Vec2 ImageRegion::lower_left(int /*width*/, int height) const {
  switch (kind) {
    case Kind::rectangle:
      return {x0, y1};
    case Kind::disc:
      return {cx - r, cy + r};
    case Kind::whole:
      break;
  }
  return {0.0, static_cast<double>(height)};
}

std::string ImageRegion::describe() const {
  switch (kind) {
    case Kind::rectangle:
      return fmt::format("rectangle ({}, {}) - ({}, {}) px", x0, y0, x1, y1);
    case Kind::disc:
      return fmt::format("disc centre ({}, {}) radius {} px", cx, cy, r);
    case Kind::whole:
      break;
  }
  return "whole image";
}

Image8 region_mask(const ImageRegion& region, int width, int height, double margin) {
  Image8 m(width, height, 1);
  if (region.kind == ImageRegion::Kind::whole) return m;
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const double x = c + 0.5, y = r + 0.5;
      bool in = false;
      if (region.kind == ImageRegion::Kind::rectangle) {
        in = x >= region.x0 - margin && x <= region.x1 + margin && y >= region.y0 - margin &&
             y <= region.y1 + margin;
      } else {
        in = std::hypot(x - region.cx, y - region.cy) <= region.r + margin;
      }
      m.at(c, r) = in;
    }
  return m;
}

void ImageScale::validate() const {
  if (pixel_size && image_width)
    throw Error("scale: give either the pixel size or the image width, not both");
  if (pixel_size && !(*pixel_size > 0.0 && std::isfinite(*pixel_size)))
    throw Error(fmt::format("pixel size {} m: expected a positive number", *pixel_size));
  if (image_width && !(*image_width > 0.0 && std::isfinite(*image_width)))
    throw Error(fmt::format("image width {} m: expected a positive number", *image_width));
  if (!std::isfinite(offset.x) || !std::isfinite(offset.y))
    throw Error("offset: expected finite numbers");
}

double ImageScale::resolve(int width_px) const {
  if (pixel_size) return *pixel_size;
  if (image_width) return *image_width / width_px;
  return 1.0;
}

PixelToModel pixel_to_model(const ImageRegion& region, const ImageScale& scale, int width,
                            int height) {
  PixelToModel m;
  m.scale = scale.resolve(width);
  m.lower_left = region.lower_left(width, height);
  m.offset = scale.offset;
  return m;
}

Domain model_domain(const ImageRegion& region, const PixelToModel& map, int width, int height) {
  if (region.kind == ImageRegion::Kind::disc)
    return Domain::circle(map({region.cx, region.cy}), region.r * map.scale);
  const Domain px = region.pixel_domain(width, height);
  const Vec2 a = map({px.x0, px.y1}), b = map({px.x1, px.y0});
  return Domain::rectangle(a.x, a.y, b.x, b.y);
}

}  // namespace demdfn
