// Crack ends from the deficit profile of windows along each crack's axis.
#include "inversion/crack_ends.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace demdfn {

namespace {

struct Axis {
  Vec2 centre, u;
};

// Principal axis of the cells, weighted by their positive deficits (equal weights when none).
Axis weighted_axis(const ExtractedCrack& c, const DeficitField& f) {
  double total = 0.0;
  for (std::size_t k : c.cells) total += std::max(0.0, f.deficit[k]);
  const auto weight = [&](std::size_t k) {
    return total > 0.0 ? std::max(0.0, f.deficit[k]) : 1.0;
  };
  double sw = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t k : c.cells) {
    sw += weight(k);
    mx += weight(k) * f.raster.cx(k);
    my += weight(k) * f.raster.cy(k);
  }
  mx /= sw;
  my /= sw;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t k : c.cells) {
    const double dx = f.raster.cx(k) - mx, dy = f.raster.cy(k) - my;
    sxx += weight(k) * dx * dx;
    sxy += weight(k) * dx * dy;
    syy += weight(k) * dy * dy;
  }
  const double s2 = f.raster.spacing * f.raster.spacing;
  const double angle = sxx + syy > 1e-24 * s2 * sw ? 0.5 * std::atan2(2.0 * sxy, sxx - syy)
                                                   : c.angle_deg * std::numbers::pi / 180.0;
  return {{mx, my}, {std::cos(angle), std::sin(angle)}};
}

// The deficit profile: D[k] at axial position t0 + (k + 1/2) step.
struct Profile {
  double t0 = 0.0, step = 0.0;
  std::vector<double> d;
  double t(std::size_t k) const { return t0 + (static_cast<double>(k) + 0.5) * step; }
};

// Index range [first, last] of the profile that belongs to the crack: from the largest value
// outwards, up to where the profile averaged over a window diameter first reaches zero or,
// failing that, its lowest point (another crack within reach). The average keeps the gaps
// between particles that small windows fall into from ending the crack.
std::pair<std::size_t, std::size_t> crack_span(const Profile& p, double t_lo, double t_hi,
                                               double diameter) {
  const std::size_t n = p.d.size();
  const auto half = static_cast<std::size_t>(0.5 * diameter / p.step);
  std::vector<double> sum(n + 1, 0.0), avg(n);
  for (std::size_t k = 0; k < n; ++k) sum[k + 1] = sum[k] + p.d[k];
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k >= half ? k - half : 0, hi = std::min(n, k + half + 1);
    avg[k] = (sum[hi] - sum[lo]) / static_cast<double>(hi - lo);
  }
  std::size_t peak = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (p.t(k) >= t_lo && p.t(k) <= t_hi && avg[k] > avg[peak]) peak = k;
  std::size_t last = peak, low = peak;
  for (std::size_t k = peak; k < n; ++k) {
    if (avg[k] < avg[low]) low = k;
    last = low;
    if (avg[k] <= 0.0) break;
  }
  std::size_t first = peak;
  low = peak;
  for (std::size_t k = peak + 1; k-- > 0;) {
    if (avg[k] < avg[low]) low = k;
    first = low;
    if (avg[k] <= 0.0) break;
  }
  return {first, last};
}

void refine(ExtractedCrack& c, const DeficitField& f, const DeficitProbe& probe, double step) {
  const Axis axis = weighted_axis(c, f);
  const auto axial = [&](std::size_t k) {
    return (f.raster.cx(k) - axis.centre.x) * axis.u.x +
           (f.raster.cy(k) - axis.centre.y) * axis.u.y;
  };
  double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
  for (std::size_t k : c.cells) {
    t_lo = std::min(t_lo, axial(k));
    t_hi = std::max(t_hi, axial(k));
  }
  // A cracked window's centre lies within R_w + w of the crack; the profile reaches a window
  // radius and a spacing further, where its deficit is zero again.
  const double rw = f.radius, w = f.band_half_width, s = f.raster.spacing;
  const double reach = rw + w;
  Profile p;
  p.step = step;
  p.t0 = t_lo - (reach + rw + s);
  const auto n = static_cast<std::size_t>(std::ceil((t_hi + reach + rw + s - p.t0) / step));
  for (std::size_t k = 0; k < n; ++k) p.d.push_back(probe(axis.centre + p.t(k) * axis.u));
  const auto [first, last] = crack_span(p, t_lo, t_hi, 2.0 * rw);

  // Start from the cells' extent and iterate: plateau inside [a + reach, b - reach], then each
  // end from its tail beyond the last window wholly inside the crack.
  double a = t_lo - 0.5 * s, b = t_hi + 0.5 * s;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const double mid = 0.5 * (a + b);
    const double in_hi = std::max(mid, b - reach), in_lo = std::min(mid, a + reach);
    double inside = 0.0, peak = 0.0;
    std::size_t count = 0;
    for (std::size_t k = first; k <= last; ++k) {
      peak = std::max(peak, p.d[k]);
      if (p.t(k) >= a + reach && p.t(k) <= b - reach) inside += p.d[k], ++count;
    }
    const double plateau = count ? inside / static_cast<double>(count) : peak;
    if (!(plateau > 0.0)) return;
    double upper = 0.0, lower = 0.0;
    for (std::size_t k = first; k <= last; ++k) {
      // The windows on either side of the start of a tail count for the part beyond it.
      const double lo_edge = p.t(k) - 0.5 * step, hi_edge = p.t(k) + 0.5 * step;
      upper += p.d[k] * std::clamp(hi_edge - in_hi, 0.0, step);
      lower += p.d[k] * std::clamp(in_lo - lo_edge, 0.0, step);
    }
    b = in_hi + upper / plateau;
    a = in_lo - lower / plateau;
  }
  c.end_a = axis.centre + a * axis.u;
  c.end_b = axis.centre + b * axis.u;
  c.length = b - a;
  double deg = std::atan2(axis.u.y, axis.u.x) * 180.0 / std::numbers::pi;
  if (deg < 0.0) deg += 180.0;
  if (deg >= 180.0) deg -= 180.0;
  c.angle_deg = deg;
}

}  // namespace

void estimate_ends_from_deficits(std::vector<ExtractedCrack>& cracks, const DeficitField& field,
                                 const DeficitProbe& probe, const DeficitProfileOptions& options) {
  double step = options.step;
  if (!(step > 0.0))
    step = field.band_half_width > 0.0 ? std::min(0.25 * field.radius, field.band_half_width / 3.0)
                                       : 0.25 * field.radius;
  for (ExtractedCrack& c : cracks) refine(c, field, probe, step);
}

}  // namespace demdfn
