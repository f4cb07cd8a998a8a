// Uniform cell grid with counting-sort binning. Used to find all pairs of disks whose
// centres are closer than a cut-off (contact detection, bond creation, measurements).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace demdfn {

class CellGrid {
 public:
  // Bins points (x[k], y[k]) into square cells of side >= cell_size.
  void build(std::span<const double> x, std::span<const double> y, double cell_size);

  // Calls visit(a, b) once for every pair a < b with |p_a - p_b| < cutoff(a, b) where the
  // cut-off never exceeds the cell size. Pairs are visited in increasing (a, b) order of a,
  // and for each a in increasing b.
  template <class Cutoff, class Visit>
  void for_each_pair(std::span<const double> x, std::span<const double> y, Cutoff cutoff,
                     Visit visit) const;

  // Indices of points within `radius` of (px, py), in increasing index order.
  void query_disc(std::span<const double> x, std::span<const double> y, double px, double py,
                  double radius, std::vector<std::uint32_t>& out) const;

  // Calls visit(k) for every point within `radius` of (px, py), in cell order (for sums that
  // do not depend on the order, without collecting the indices).
  template <class Visit>
  void for_each_in_disc(std::span<const double> x, std::span<const double> y, double px, double py,
                        double radius, Visit visit) const;

  // Calls visit(first, last) once per row of cells that the disc's bounding box covers, with
  // [first, last) the positions in order() of the points in that row's covered cells (the
  // cells of a row are consecutive there). Lets a caller scan its own copy of per-point data
  // laid out in that order.
  template <class Visit>
  void for_each_row_span(double px, double py, double radius, Visit visit) const;

  // Point indices sorted by cell (cells row by row), then by index.
  std::span<const std::uint32_t> order() const { return order_; }

  double cell_size() const { return cell_; }

 private:
  std::size_t cell_of(double px, double py, std::uint32_t& row) const;

  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  std::int64_t nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;     // per cell, into order_
  std::vector<std::uint32_t> order_;     // point indices sorted by cell, then index
  std::vector<std::uint32_t> cell_id_;   // per point
  std::vector<std::uint32_t> cell_row_;  // per point: its cell's row (no division per pair search)
};

template <class Cutoff, class Visit>
void CellGrid::for_each_pair(std::span<const double> x, std::span<const double> y, Cutoff cutoff,
                             Visit visit) const {
  const std::size_t n = x.size();
  std::vector<std::uint32_t> partners;
  for (std::size_t a = 0; a < n; ++a) {
    const std::int64_t c = cell_id_[a];
    const std::int64_t cy = cell_row_[a], cx = c - cy * nx_;
    // The three cells of a row around cx are consecutive in order_: one range per row.
    const std::int64_t first_x = std::max<std::int64_t>(cx - 1, 0);
    const std::int64_t last_x = std::min<std::int64_t>(cx + 1, nx_ - 1);
    partners.clear();
    for (std::int64_t yy = std::max<std::int64_t>(cy - 1, 0);
         yy <= std::min<std::int64_t>(cy + 1, ny_ - 1); ++yy) {
      const std::uint32_t end = start_[static_cast<std::size_t>(yy * nx_ + last_x + 1)];
      for (std::uint32_t s = start_[static_cast<std::size_t>(yy * nx_ + first_x)]; s < end; ++s) {
        const std::uint32_t b = order_[s];
        if (b <= a) continue;
        const double ddx = x[b] - x[a], ddy = y[b] - y[a];
        const double cut = cutoff(a, b);
        if (ddx * ddx + ddy * ddy < cut * cut) partners.push_back(b);
      }
    }
    // Insertion sort: a disk has a handful of partners.
    for (std::size_t k = 1; k < partners.size(); ++k)
      for (std::size_t m = k; m > 0 && partners[m] < partners[m - 1]; --m)
        std::swap(partners[m], partners[m - 1]);
    for (std::uint32_t b : partners) visit(a, b);
  }
}

template <class Visit>
void CellGrid::for_each_row_span(double px, double py, double radius, Visit visit) const {
  const auto lo_x =
      std::max<std::int64_t>(static_cast<std::int64_t>(std::floor((px - radius - x0_) / cell_)), 0);
  const auto hi_x = std::min<std::int64_t>(
      static_cast<std::int64_t>(std::floor((px + radius - x0_) / cell_)), nx_ - 1);
  const auto lo_y = static_cast<std::int64_t>(std::floor((py - radius - y0_) / cell_));
  const auto hi_y = static_cast<std::int64_t>(std::floor((py + radius - y0_) / cell_));
  if (lo_x > hi_x) return;
  for (std::int64_t cy = std::max<std::int64_t>(lo_y, 0); cy <= std::min(hi_y, ny_ - 1); ++cy) {
    const auto row = static_cast<std::size_t>(cy * nx_);
    visit(start_[row + static_cast<std::size_t>(lo_x)],
          start_[row + static_cast<std::size_t>(hi_x) + 1]);
  }
}

template <class Visit>
void CellGrid::for_each_in_disc(std::span<const double> x, std::span<const double> y, double px,
                                double py, double radius, Visit visit) const {
  const double r2 = radius * radius;
  for_each_row_span(px, py, radius, [&](std::uint32_t first, std::uint32_t last) {
    for (std::uint32_t s = first; s < last; ++s) {
      const std::uint32_t k = order_[s];
      const double dx = x[k] - px, dy = y[k] - py;
      if (dx * dx + dy * dy <= r2) visit(k);
    }
  });
}

}  // namespace demdfn
