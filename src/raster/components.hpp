// Connected components of a binary raster (8-connectivity: cells sharing an edge or a
// corner belong together). Labels are numbered 0, 1, ... in the order of each component's
// first cell in row-major order (j * nx + i, row 0 first), cells listed in that order.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace demdfn {

// Geometry of a raster: cell (i, j) has its centre at (x0 + i * spacing, y0 + j * spacing).
struct RasterGeometry {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0;
  double spacing = 1.0;
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  double cx(std::size_t k) const { return x0 + static_cast<double>(k % nx) * spacing; }
  double cy(std::size_t k) const { return y0 + static_cast<double>(k / nx) * spacing; }
};

struct Components {
  std::vector<std::int32_t> label;              // per cell, -1 for background
  std::vector<std::vector<std::size_t>> cells;  // per component
  std::size_t count() const { return cells.size(); }
};

// Throws demdfn::Error when mask.size() != nx * ny.
Components label_components(const std::vector<std::uint8_t>& mask, int nx, int ny);

}  // namespace demdfn
