#include "particles/packing.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace demdfn {

double sample_width(const SampleParams& s) {
  return s.shape == SampleParams::Shape::disc ? s.diameter : s.width;
}
double sample_height(const SampleParams& s) {
  return s.shape == SampleParams::Shape::disc ? s.diameter : s.height;
}

// True when a disk of radius r at (x, y) lies inside the sample (with a relative slack so
// that lattice points exactly on the inset boundary are kept).
bool inside(const SampleParams& s, double x, double y, double r) {
  const double eps = 1e-9 * r;
  if (s.shape == SampleParams::Shape::disc) {
    const double c = 0.5 * s.diameter;
    return std::hypot(x - c, y - c) <= c - r + eps;
  }
  return x >= r - eps && x <= s.width - r + eps && y >= r - eps && y <= s.height - r + eps;
}

void require_room(const SampleParams& s, double r) {
  if (!(r > 0.0)) throw Error("packing: radius must be positive");
  if (sample_width(s) < 2.0 * r || sample_height(s) < 2.0 * r)
    throw Error("packing: the sample is smaller than one particle");
}

namespace {

// Lattice points origin + k*row_step (+ row_shift on odd rows) + m*col_step, kept when the
// disk lies inside the sample. Rectangles start at the lower-left corner; discs are centred
// on a lattice point so that the packing is symmetric about the loaded diameter.
Packing lattice_packing(const SampleParams& s, double r, double row_step, double row_shift) {
  require_room(s, r);
  Packing p;
  const double col_step = 2.0 * r;
  const bool disc = s.shape == SampleParams::Shape::disc;
  const double w = sample_width(s), h = sample_height(s);
  const double ox = disc ? 0.5 * w : r, oy = disc ? 0.5 * h : r;
  const long k_lo = disc ? -static_cast<long>(std::ceil(0.5 * h / row_step)) : 0;
  const long k_hi = static_cast<long>(std::ceil(h / row_step));
  const long m_lo = disc ? -static_cast<long>(std::ceil(0.5 * w / col_step)) - 1 : -1;
  const long m_hi = static_cast<long>(std::ceil(w / col_step));
  for (long k = k_lo; k <= k_hi; ++k) {
    const double y = oy + static_cast<double>(k) * row_step;
    const double shift = (k % 2 == 0) ? 0.0 : row_shift;
    for (long m = m_lo; m <= m_hi; ++m) {
      const double x = ox + shift + col_step * static_cast<double>(m);
      if (!inside(s, x, y, r)) continue;
      p.x.push_back(x);
      p.y.push_back(y);
      p.r.push_back(r);
    }
  }
  return p;
}

}  // namespace

Packing hexagonal_packing(const SampleParams& s, double r) {
  return lattice_packing(s, r, std::sqrt(3.0) * r, r);
}

Packing square_packing(const SampleParams& s, double r) {
  return lattice_packing(s, r, 2.0 * r, 0.0);
}

}  // namespace demdfn
