#include "core/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace demdfn {

void CellGrid::build(std::span<const double> x, std::span<const double> y, double cell_size) {
  const std::size_t n = x.size();
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    throw Error("cell grid: cell size must be positive and finite");
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  if (n > 0) {
    xmin = xmax = x[0];
    ymin = ymax = y[0];
    for (std::size_t k = 1; k < n; ++k) {
      xmin = std::min(xmin, x[k]);
      xmax = std::max(xmax, x[k]);
      ymin = std::min(ymin, y[k]);
      ymax = std::max(ymax, y[k]);
    }
  }
  if (!std::isfinite(xmin + xmax + ymin + ymax))
    throw Error("cell grid: a particle position is not finite");
  cell_ = cell_size;
  x0_ = xmin;
  y0_ = ymin;
  // Cap the cell count so that a few far-flung particles cannot exhaust memory.
  const double span = std::max(xmax - xmin, ymax - ymin);
  const double max_cells_per_side = std::max(1.0, std::sqrt(4.0 * static_cast<double>(n)) + 1.0);
  if (span / cell_ > max_cells_per_side) cell_ = span / max_cells_per_side;
  nx_ = static_cast<std::int64_t>((xmax - xmin) / cell_) + 1;
  ny_ = static_cast<std::int64_t>((ymax - ymin) / cell_) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_ * ny_);
  start_.assign(cells + 1, 0);
  cell_id_.resize(n);
  cell_row_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    cell_id_[k] = static_cast<std::uint32_t>(cell_of(x[k], y[k], cell_row_[k]));
    ++start_[cell_id_[k] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  order_.resize(n);
  std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k) order_[cursor[cell_id_[k]]++] = static_cast<std::uint32_t>(k);
}

std::size_t CellGrid::cell_of(double px, double py, std::uint32_t& row) const {
  std::int64_t cx = static_cast<std::int64_t>((px - x0_) / cell_);
  std::int64_t cy = static_cast<std::int64_t>((py - y0_) / cell_);
  cx = std::clamp<std::int64_t>(cx, 0, nx_ - 1);
  cy = std::clamp<std::int64_t>(cy, 0, ny_ - 1);
  row = static_cast<std::uint32_t>(cy);
  return static_cast<std::size_t>(cy * nx_ + cx);
}

void CellGrid::query_disc(std::span<const double> x, std::span<const double> y, double px,
                          double py, double radius, std::vector<std::uint32_t>& out) const {
  out.clear();
  for_each_in_disc(x, y, px, py, radius, [&out](std::uint32_t k) { out.push_back(k); });
  std::sort(out.begin(), out.end());
}

}  // namespace demdfn
