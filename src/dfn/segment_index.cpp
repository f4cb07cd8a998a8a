// Uniform-grid segment index: conservative row-by-row rasterisation and counting-sort fill.
#include "dfn/segment_index.hpp"

#include "core/error.hpp"

namespace demdfn {

template <class Emit>
void SegmentIndex::rasterise(std::size_t k, Emit emit) const {
  const double ax = ax_[k], ay = ay_[k], bx = bx_[k], by = by_[k];
  // A margin of a millionth of a cell makes the raster a superset of the exact cell cover,
  // whatever the rounding of the band clipping below.
  const double eps = 1e-6 * cell_;
  const double ylo = std::min(ay, by), yhi = std::max(ay, by);
  const auto cy0 = std::clamp<std::int64_t>(
      static_cast<std::int64_t>(std::floor((ylo - eps - y0_) / cell_)), 0, ny_ - 1);
  const auto cy1 = std::clamp<std::int64_t>(
      static_cast<std::int64_t>(std::floor((yhi + eps - y0_) / cell_)), 0, ny_ - 1);
  const double dy = by - ay;
  for (std::int64_t cy = cy0; cy <= cy1; ++cy) {
    double xa, xb;
    const double band0 = y0_ + static_cast<double>(cy) * cell_ - eps;
    const double band1 = band0 + cell_ + 2.0 * eps;
    if (dy == 0.0) {
      xa = std::min(ax, bx);
      xb = std::max(ax, bx);
    } else {
      // Part of the segment inside the band [band0, band1].
      double t0 = (band0 - ay) / dy, t1 = (band1 - ay) / dy;
      if (t0 > t1) std::swap(t0, t1);
      t0 = std::max(t0, 0.0);
      t1 = std::min(t1, 1.0);
      if (t0 > t1) continue;
      const double xs = ax + t0 * (bx - ax), xe = ax + t1 * (bx - ax);
      xa = std::min(xs, xe);
      xb = std::max(xs, xe);
    }
    const auto cx0 = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((xa - eps - x0_) / cell_)), 0, nx_ - 1);
    const auto cx1 = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((xb + eps - x0_) / cell_)), 0, nx_ - 1);
    for (std::int64_t cx = cx0; cx <= cx1; ++cx) emit(static_cast<std::size_t>(cy * nx_ + cx));
  }
}

void SegmentIndex::build(const FractureSet& set, double cell_size) {
  ax_.clear();
  ay_.clear();
  bx_.clear();
  by_.clear();
  fracture_.clear();
  segment_.clear();
  Box box;
  for (std::size_t f = 0; f < set.fractures.size(); ++f) {
    const auto& pts = set.fractures[f].points;
    for (std::size_t s = 0; s + 1 < pts.size(); ++s) {
      ax_.push_back(pts[s].x);
      ay_.push_back(pts[s].y);
      bx_.push_back(pts[s + 1].x);
      by_.push_back(pts[s + 1].y);
      fracture_.push_back(static_cast<std::uint32_t>(f));
      segment_.push_back(static_cast<std::uint32_t>(s));
      box.add(pts[s]);
      box.add(pts[s + 1]);
    }
  }
  const std::size_t n = ax_.size();
  if (n >= 0xffffffffu) throw Error("segment index: more than 4 billion segments");
  if (n == 0) {
    nx_ = ny_ = 0;
    start_.assign(1, 0);
    items_.clear();
    return;
  }
  if (!std::isfinite(box.x0 + box.x1 + box.y0 + box.y1))
    throw Error("segment index: a fracture has a non-finite coordinate");
  const double w = box.width(), h = box.height();
  const double span = std::max(w, h);
  double c = cell_size;
  if (!(c > 0.0) || !std::isfinite(c)) {
    c = std::sqrt(std::max(w * h, 1e-300) / static_cast<double>(n));
    c = std::max(c, span / 4096.0);
  }
  if (!(c > 0.0)) c = 1.0;  // all segments on one point
  // Cap the number of cells.
  const double max_cells = 16.0 * static_cast<double>(n) + 1024.0;
  while ((std::floor(w / c) + 1.0) * (std::floor(h / c) + 1.0) > max_cells) c *= 1.25;
  cell_ = c;
  x0_ = box.x0;
  y0_ = box.y0;
  nx_ = static_cast<std::int64_t>(w / c) + 1;
  ny_ = static_cast<std::int64_t>(h / c) + 1;
  const std::size_t cells = static_cast<std::size_t>(nx_ * ny_);
  start_.assign(cells + 1, 0);
  for (std::size_t k = 0; k < n; ++k) rasterise(k, [&](std::size_t cell) { ++start_[cell + 1]; });
  for (std::size_t cc = 0; cc < cells; ++cc) start_[cc + 1] += start_[cc];
  if (start_[cells] >= 0xffffffffu) throw Error("segment index: too many cell entries");
  items_.resize(start_[cells]);
  std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
    rasterise(k, [&](std::size_t cell) { items_[cursor[cell]++] = static_cast<std::uint32_t>(k); });
}

void SegmentIndex::query(Vec2 p, Vec2 q, double pad, std::vector<std::uint32_t>& out) const {
  out.clear();
  for_each_candidate(p, q, pad, [&](std::uint32_t k) { out.push_back(k); });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace demdfn
