// P21 on a grid over a target area (fractopo's contour grid, on square cells): each cell's
// trace length inside the cell and the area, divided by the part of the cell inside the area.
// Cells less than a quarter inside the area have no value (NaN).
#pragma once
#include <cstddef>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

struct IntensityGrid {
  int nx = 0, ny = 0;
  double x0 = 0, y0 = 0, cell = 0;  // cell (i, j) covers [x0 + i cell, x0 + (i + 1) cell) x ...
  std::vector<double> p21;          // values[j * nx + i], j from the bottom; NaN: no value
};

// `cells_across`: cells along the longer side of the area's bounding box (>= 1). The share of
// a cell inside the area is measured on 16 x 16 sample points.
IntensityGrid p21_grid(const FractureSet& traces, const Domain& area, int cells_across = 20);

}  // namespace demdfn
