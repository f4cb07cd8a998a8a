// Step 9 of the image pipeline: the part of the image kept, and the change from pixel
// coordinates to the model's physical coordinates.
//
// Region (in pixel coordinates, x to the right, y down, (0, 0) the top-left image corner):
// the whole image, a rectangle [x0, x1] x [y0, y1], or a disc of centre (cx, cy) and radius
// r (a Brazilian disc). It must lie inside the image. Traces are clipped at its boundary
// (dfn/clip.hpp): a trace crossing the circle ends exactly on it. Pixels farther than a
// margin outside the region are set to rock before thinning, so that only fractures near the
// region are traced, while those crossing its boundary are traced through it and cut cleanly.
//
// Scale: pixel_size (m per pixel), or image_width (physical width of the whole image, m, so
// pixel_size = image_width / width in pixels). With neither the result stays in pixel units.
//
// Placement: the y axis is flipped so that physical y points up, and the region is moved so
// that a rectangle (or the whole image) occupies [0, W] x [0, H] and a disc of diameter D is
// centred at (D/2, D/2), as demdfn's rectangular and disc samples are; `offset` is added last.
//   x = (px - left) * s + offset.x,   y = (bottom - py) * s + offset.y
// with (left, bottom) the region's lower-left corner in pixel coordinates.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dfn/fracture.hpp"
#include "raster/image.hpp"

namespace demdfn {

struct ImageRegion {
  enum class Kind : std::uint8_t { whole, rectangle, disc };
  Kind kind = Kind::whole;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  // rectangle (px)
  double cx = 0.0, cy = 0.0, r = 0.0;             // disc (px)

  static ImageRegion rectangle(double x0, double y0, double x1, double y1);
  static ImageRegion disc(double cx, double cy, double r);

  // Throws demdfn::Error when the region is empty or not inside a width x height image.
  void validate(int width, int height) const;
  // The region as a Domain in pixel coordinates.
  Domain pixel_domain(int width, int height) const;
  // Lower-left corner (left, bottom) in pixel coordinates.
  Vec2 lower_left(int width, int height) const;
  std::string describe() const;
};

// 1 where a pixel centre lies within `margin` px of the region (inside or outside).
Image8 region_mask(const ImageRegion& region, int width, int height, double margin = 0.0);

struct ImageScale {
  std::optional<double> pixel_size;   // m per pixel
  std::optional<double> image_width;  // m
  Vec2 offset;                        // m, added after placement

  void validate() const;  // throws demdfn::Error
  // m per pixel (1 when neither is given: pixel units).
  double resolve(int width_px) const;
  bool physical() const { return pixel_size.has_value() || image_width.has_value(); }
};

// Pixel coordinates -> physical, for a point of an image of width x height.
struct PixelToModel {
  double scale = 1.0;
  Vec2 lower_left;  // px
  Vec2 offset;
  Vec2 operator()(Vec2 px) const {
    return {(px.x - lower_left.x) * scale + offset.x, (lower_left.y - px.y) * scale + offset.y};
  }
};

PixelToModel pixel_to_model(const ImageRegion& region, const ImageScale& scale, int width,
                            int height);

// The region's Domain in model coordinates (what the returned FractureSet carries).
Domain model_domain(const ImageRegion& region, const PixelToModel& map, int width, int height);

}  // namespace demdfn
