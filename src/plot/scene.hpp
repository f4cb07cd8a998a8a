// Scene images: the sample itself in physical coordinates with equal aspect ratio, disks
// coloured by a per-disk value (with a colour bar) or by category (with a legend), and
// overlays (bonds, fractures, crack events, labels). For "sample with cracks" and DFN
// pictures; draws 10^5 disks in well under a second.
#pragma once
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/colormap.hpp"
#include "plot/overlay.hpp"

namespace demdfn::plot {

struct Disks {
  std::vector<double> x{}, y{}, r{};  // centres and radii (physical units)
  // Colouring, first that applies: `value` (through SceneImage::color, NaN drawn as no data),
  // `category` (palette colour or category_colors[c]; legend names from category_names),
  // otherwise the single `color`.
  std::vector<double> value{};
  std::vector<int> category{};
  std::vector<std::string> category_names{};
  std::vector<Rgb> category_colors{};
  Rgb color = colors::disk;
  bool outlines = true;  // a darker rim where disks are at least 3 pixels in radius
};

struct SceneImage {
  std::string title{};
  // Limits unset: the bounding box of disks and overlays, padded by 2 %.
  Axis x_axis{"x (m)", 1.0, {}, {}, 0.02}, y_axis{"y (m)", 1.0, {}, {}, 0.02};
  Disks disks;
  ColorScale color;  // used when disks.value is given
  Overlays overlays;
  LegendPlace legend = LegendPlace::below;

  Pixel pixel_of(double x, double y, int width, int height) const;

  // Writes the figure; throws demdfn::Error naming the path when it cannot be written, or when
  // the disk arrays have inconsistent lengths.
  void save_png(const std::string& path, int width = 1200, int height = 1000) const;
};

}  // namespace demdfn::plot
