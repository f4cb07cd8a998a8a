// Mauldon circular-window estimators, with the segment index to visit only nearby traces.
#include "dfn/mauldon.hpp"

#include <fmt/core.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "dfn/segment_geometry.hpp"
#include "dfn/segment_index.hpp"

namespace demdfn {

std::vector<MauldonEstimate> mauldon_estimates(const FractureSet& set,
                                               const std::vector<MauldonCircle>& circles,
                                               const Domain& area) {
  for (std::size_t k = 0; k < circles.size(); ++k) {
    const MauldonCircle& c = circles[k];
    if (!(c.radius > 0.0) || !std::isfinite(c.radius) || !std::isfinite(c.centre.x) ||
        !std::isfinite(c.centre.y))
      throw Error(fmt::format("Mauldon circle {}: radius {} must be positive and the centre finite",
                              k, c.radius));
    if (!area.contains_disc(c.centre, c.radius))
      throw Error(
          fmt::format("Mauldon circle {} (centre ({}, {}), radius {}) is not inside the "
                      "mapped area, {}: traces beyond the map would be missing; move or "
                      "shrink the circle, or give the right area",
                      k, c.centre.x, c.centre.y, c.radius, area.describe()));
  }
  SegmentIndex index;
  index.build(set);
  std::vector<MauldonEstimate> out;
  std::vector<std::uint32_t> cand;
  for (const MauldonCircle& c : circles) {
    MauldonEstimate e;
    e.circle = c;
    const Vec2 lo{c.centre.x - c.radius, c.centre.y - c.radius};
    const Vec2 hi{c.centre.x + c.radius, c.centre.y + c.radius};
    index.query(lo, hi, 0.0, cand);
    const double r2 = c.radius * c.radius;
    auto inside = [&](Vec2 p) { return dot(p - c.centre, p - c.centre) < r2; };
    for (std::uint32_t k : cand) {
      e.intersections += static_cast<std::size_t>(
          segment_circle_crossings(index.a(k), index.b(k), c.centre, c.radius));
      const Fracture& f = set.fractures[index.fracture(k)];
      const std::uint32_t s = index.segment(k);
      if (s == 0 && inside(f.points.front())) ++e.ends_inside;
      if (s + 1 == f.segment_count() && inside(f.points.back())) ++e.ends_inside;
    }
    const double r = c.radius, m = static_cast<double>(e.intersections),
                 n = static_cast<double>(e.ends_inside);
    e.p21 = m / (4.0 * r);
    e.p20 = n / (2.0 * std::numbers::pi * r * r);
    e.mean_length_defined = e.ends_inside > 0;
    e.mean_length = e.mean_length_defined ? 0.5 * std::numbers::pi * r * m / n
                                          : std::numeric_limits<double>::quiet_NaN();
    out.push_back(e);
  }
  return out;
}

MauldonEstimate mauldon_estimate(const FractureSet& set, const MauldonCircle& circle,
                                 const Domain& area) {
  return mauldon_estimates(set, {circle}, area).front();
}

}  // namespace demdfn
