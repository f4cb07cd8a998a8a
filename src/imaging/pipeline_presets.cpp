#include "imaging/pipeline_presets.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace demdfn {

namespace {

constexpr double kReferenceSide = 512.0;  // px: FracPaQ's Orkney photograph

// Sizes of the 512 px reference scaled by s.
struct Scaler {
  double s = 1.0;
  double length(double px) const { return px * s; }
  int area(double px2) const { return static_cast<int>(std::lround(px2 * s * s)); }
  // An odd kernel, or 0 (off) when it would be smaller than 3.
  int kernel(double px) const {
    const int k = static_cast<int>(std::lround(px * s));
    if (k < 3) return 0;
    return k % 2 ? k : k + 1;
  }
};

ImagePipelineOptions outcrop(const Scaler& z) {
  ImagePipelineOptions o;
  o.binarise.smooth = z.length(1.5);
  o.binarise.background_median = z.kernel(41);
  o.binarise.method = ThresholdMethod::fixed;
  o.binarise.value = 221;
  o.clean.close = z.kernel(3);
  o.clean.min_component = z.area(100);
  o.clean.fill_holes = z.area(10);
  o.graph.spur = z.length(15);
  o.graph.bridge_gap = z.length(30);
  o.min_length = z.length(25);
  return o;
}

// What the line-filter presets set apart (px at 512 px).
struct LineSizes {
  double max_width, min_component, spur, bridge, min_length;
};

// Thin cracks by the line filter (imaging/ridge_filter.hpp): smooth 1, filter at 1.5, Otsu on
// its strength, close 5 px gaps (the filter's slope term cuts a line beside a crossing one).
ImagePipelineOptions thin_lines(const Scaler& z, const LineSizes& l) {
  ImagePipelineOptions o;
  o.binarise.smooth = z.length(1.0);
  o.binarise.ridge = std::max(0.7, z.length(1.5));
  o.binarise.method = ThresholdMethod::otsu;
  o.clean.close = z.kernel(5);
  o.clean.max_width = std::max(2, static_cast<int>(std::lround(z.length(l.max_width))));
  o.clean.min_component = z.area(l.min_component);
  o.clean.fill_holes = z.area(10);
  o.graph.spur = z.length(l.spur);
  o.graph.bridge_gap = z.length(l.bridge);
  o.min_length = z.length(l.min_length);
  return o;
}

}  // namespace

const char* to_string(ImageKind kind) {
  switch (kind) {
    case ImageKind::outcrop_photo:
      return "outcrop-photo";
    case ImageKind::drone_orthomosaic:
      return "drone-orthomosaic";
    case ImageKind::thin_section:
      return "thin-section";
    case ImageKind::binary_map:
      return "binary-map";
  }
  return "?";
}

ImageKind parse_image_kind(const std::string& name) {
  for (ImageKind k : {ImageKind::outcrop_photo, ImageKind::drone_orthomosaic,
                      ImageKind::thin_section, ImageKind::binary_map})
    if (name == to_string(k)) return k;
  throw Error(
      fmt::format("unknown preset '{}': expected outcrop-photo, drone-orthomosaic, thin-section or "
                  "binary-map",
                  name));
}

ImagePipelineOptions preset_options(ImageKind kind, int width, int height) {
  Scaler z;
  if (width > 0 && height > 0) z.s = std::min(width, height) / kReferenceSide;
  ImagePipelineOptions o;
  switch (kind) {
    case ImageKind::outcrop_photo:
      return outcrop(z);
    case ImageKind::drone_orthomosaic:
      return thin_lines(
          z, {.max_width = 8, .min_component = 30, .spur = 10, .bridge = 20, .min_length = 20});
    case ImageKind::thin_section:
      return thin_lines(
          z, {.max_width = 6, .min_component = 25, .spur = 8, .bridge = 12, .min_length = 15});
    case ImageKind::binary_map:
      o.clean.close = z.kernel(5);
      o.clean.min_component = z.area(30);
      o.clean.fill_holes = z.area(10);
      o.graph.spur = z.length(10);
      o.graph.bridge_gap = z.length(25);
      o.min_length = z.length(20);
      return o;
  }
  return o;
}

}  // namespace demdfn
