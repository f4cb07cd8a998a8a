// Field maps: a scalar on a regular grid of nx x ny cells over [x0, x1] x [y0, y1], drawn as
// coloured cells with y pointing up, physical axes, a colour bar, and overlays (true
// fractures, measurement windows, crack events, labels) on top. The coordination map
// ("coordination cloud chart") of SPEC section 5 is one.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/colormap.hpp"
#include "plot/overlay.hpp"

namespace demdfn::plot {

enum class NoDataStyle { grey, hatched };

struct FieldMap {
  std::string title{};
  int nx = 0, ny = 0;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;  // physical extent of the grid
  // Row-major from the bottom row: values[j * nx + i] is cell (i, j), i along x, j along y.
  // NaN (or any non-finite value) is "no data".
  std::vector<double> values{};
  Axis x_axis{"x (m)"}, y_axis{"y (m)"};  // limits unset: the grid extent, without padding
  ColorScale color;
  NoDataStyle no_data = NoDataStyle::grey;
  Overlays overlays;
  LegendPlace legend = LegendPlace::below;  // for named overlays

  FieldMap() = default;
  // An nx x ny grid over the extent, every cell NaN.
  FieldMap(int nx, int ny, double x0, double x1, double y0, double y1);

  double& at(int i, int j) { return values[static_cast<std::size_t>(j) * nx + i]; }
  double at(int i, int j) const { return values[static_cast<std::size_t>(j) * nx + i]; }
  // Physical centre of cell (i, j).
  double cell_x(int i) const { return x0 + (i + 0.5) * (x1 - x0) / nx; }
  double cell_y(int j) const { return y0 + (j + 0.5) * (y1 - y0) / ny; }

  // Where the physical point (x, y) lands in a width x height picture (the same layout as
  // save_png).
  Pixel pixel_of(double x, double y, int width, int height) const;

  // Writes the figure; throws demdfn::Error naming the path when it cannot be written, or when
  // the grid is inconsistent (values.size() != nx * ny, empty extent).
  void save_png(const std::string& path, int width = 1200, int height = 1000) const;
};

}  // namespace demdfn::plot
