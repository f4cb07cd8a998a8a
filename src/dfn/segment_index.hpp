// Spatial index over the segments of a fracture set: a uniform grid in which every segment
// is registered in each cell its path crosses (row by row, conservatively). A query with a
// short segment (a bond link) then looks at the one to four cells under it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

class SegmentIndex {
 public:
  // Registers every segment of `set`. cell_size <= 0 picks about one segment per cell;
  // the cell count is capped (16 per segment + 1024) by enlarging cells.
  void build(const FractureSet& set, double cell_size = 0.0);

  std::size_t size() const { return ax_.size(); }
  double cell_size() const { return cell_; }
  Vec2 a(std::size_t k) const { return {ax_[k], ay_[k]}; }
  Vec2 b(std::size_t k) const { return {bx_[k], by_[k]}; }
  std::uint32_t fracture(std::size_t k) const { return fracture_[k]; }  // index in the set
  std::uint32_t segment(std::size_t k) const { return segment_[k]; }    // index in the polyline

  // Calls visit(k) for each segment registered in a cell overlapping the bounding box of
  // pq grown by `pad`. A segment spanning several of those cells is visited once per cell.
  template <class Visit>
  void for_each_candidate(Vec2 p, Vec2 q, double pad, Visit visit) const;

  // Unique candidate segments, sorted by index.
  void query(Vec2 p, Vec2 q, double pad, std::vector<std::uint32_t>& out) const;

 private:
  template <class Emit>
  void rasterise(std::size_t k, Emit emit) const;

  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_;  // per cell, into items_
  std::vector<std::uint32_t> items_;  // segment indices, by cell then index
  std::vector<double> ax_, ay_, bx_, by_;
  std::vector<std::uint32_t> fracture_, segment_;
};

template <class Visit>
void SegmentIndex::for_each_candidate(Vec2 p, Vec2 q, double pad, Visit visit) const {
  if (nx_ == 0) return;
  const double xlo = std::min(p.x, q.x) - pad, xhi = std::max(p.x, q.x) + pad;
  const double ylo = std::min(p.y, q.y) - pad, yhi = std::max(p.y, q.y) + pad;
  const double fx0 = std::floor((xlo - x0_) / cell_), fx1 = std::floor((xhi - x0_) / cell_);
  const double fy0 = std::floor((ylo - y0_) / cell_), fy1 = std::floor((yhi - y0_) / cell_);
  if (fx1 < 0.0 || fy1 < 0.0 || fx0 >= static_cast<double>(nx_) ||
      fy0 >= static_cast<double>(ny_) || !(fx0 <= fx1) || !(fy0 <= fy1))
    return;
  const std::int64_t cx0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(fx0));
  const std::int64_t cx1 = std::min<std::int64_t>(nx_ - 1, static_cast<std::int64_t>(fx1));
  const std::int64_t cy0 = std::max<std::int64_t>(0, static_cast<std::int64_t>(fy0));
  const std::int64_t cy1 = std::min<std::int64_t>(ny_ - 1, static_cast<std::int64_t>(fy1));
  for (std::int64_t cy = cy0; cy <= cy1; ++cy)
    for (std::int64_t cx = cx0; cx <= cx1; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy * nx_ + cx);
      for (std::uint32_t s = start_[c]; s < start_[c + 1]; ++s) visit(items_[s]);
    }
}

}  // namespace demdfn
