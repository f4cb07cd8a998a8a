// Connected components of a binary raster. On a square raster, 8-connectivity (cells sharing
// an edge or a corner belong together); on a hexagonal raster (rows shifted by half a cell,
// the layout of hexagonal window grids), the 6 nearest cells. Labels are numbered 0, 1, ... in
// the order of each component's first cell in row-major order (j * nx + i, row 0 first),
// cells listed in that order.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace demdfn {

// Geometry of a raster: cell (i, j) has its centre at (x0 + i * spacing + shift_j, y0 +
// j * row_spacing), shift_j = row_shift for the rows with j % 2 == shifted_parity and 0 for the
// others (row_spacing 0: equal to spacing). A raster with a row shift is hexagonal.
struct RasterGeometry {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0;
  double spacing = 1.0;
  double row_spacing = 0.0;
  double row_shift = 0.0;
  int shifted_parity = 1;
  std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
  bool hexagonal() const { return row_shift != 0.0; }
  double cell_area() const { return spacing * (row_spacing > 0.0 ? row_spacing : spacing); }
  bool shifted(std::size_t j) const { return static_cast<int>(j % 2) == shifted_parity; }
  double cx(std::size_t k) const {
    return x0 + static_cast<double>(k % nx) * spacing + (shifted(k / nx) ? row_shift : 0.0);
  }
  double cy(std::size_t k) const {
    return y0 + static_cast<double>(k / nx) * (row_spacing > 0.0 ? row_spacing : spacing);
  }
};

struct Components {
  std::vector<std::int32_t> label;              // per cell, -1 for background
  std::vector<std::vector<std::size_t>> cells;  // per component
  std::size_t count() const { return cells.size(); }
};

// Throws demdfn::Error when mask.size() != nx * ny.
Components label_components(const std::vector<std::uint8_t>& mask, int nx, int ny);
// With the raster's neighbourhood (8 on a square raster, 6 on a hexagonal one).
Components label_components(const std::vector<std::uint8_t>& mask, const RasterGeometry& raster);

}  // namespace demdfn
