#include "dfn/area_rings.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demdfn {

namespace {

std::vector<Vec2> open_ring(std::vector<Vec2> pts) {
  if (pts.size() > 2 && pts.front() == pts.back()) pts.pop_back();
  return pts;
}

double signed_area(const std::vector<Vec2>& r) {
  double s = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) s += cross(r[k] - r[0], r[(k + 1) % r.size()] - r[0]);
  return 0.5 * s;
}

std::vector<Vec2> oriented(std::vector<Vec2> r, bool counter_clockwise) {
  if ((signed_area(r) > 0.0) != counter_clockwise) std::reverse(r.begin(), r.end());
  return r;
}

bool is_axis_rectangle(const std::vector<Vec2>& pts) {
  if (pts.size() != 4) return false;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2 a = pts[k], b = pts[(k + 1) % 4];
    if ((a.x == b.x) == (a.y == b.y)) return false;
  }
  return true;
}

}  // namespace

Domain domain_from_rings(std::vector<std::vector<Vec2>> rings) {
  if (rings.size() == 1) {
    const std::vector<Vec2> pts = open_ring(rings[0]);
    if (is_axis_rectangle(pts)) {
      Box b;
      for (Vec2 p : pts) b.add(p);
      return Domain::rectangle(b.x0, b.y0, b.x1, b.y1);
    }
    if (pts.size() >= 16) {
      Vec2 c;
      for (Vec2 p : pts) c = c + p;
      c = (1.0 / static_cast<double>(pts.size())) * c;
      double mean = 0.0, lo = 1e300, hi = 0.0;
      for (Vec2 p : pts) {
        const double r = norm(p - c);
        mean += r;
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
      mean /= static_cast<double>(pts.size());
      if (mean > 0.0 && hi - lo <= 0.01 * mean) return Domain::circle(c, mean);
    }
  }
  return Domain::polygon(std::move(rings));
}

std::vector<std::vector<std::vector<Vec2>>> polygon_parts(const Domain& d) {
  std::vector<std::vector<Vec2>> rings;
  if (d.shape == Domain::Shape::rectangle) {
    rings.push_back({{d.x0, d.y0}, {d.x1, d.y0}, {d.x1, d.y1}, {d.x0, d.y1}});
  } else if (d.shape == Domain::Shape::circle) {
    const int n = 128;
    std::vector<Vec2> ring;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      ring.push_back({d.centre.x + d.radius * std::cos(a), d.centre.y + d.radius * std::sin(a)});
    }
    rings.push_back(ring);
  } else {
    rings = d.rings;
  }
  const std::size_t n = rings.size();
  std::vector<int> depth(n, 0);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t o = 0; o < n; ++o)
      if (o != r && Domain::polygon({rings[o]}).contains(rings[r][0])) ++depth[r];
  std::vector<std::vector<std::vector<Vec2>>> parts;
  std::vector<std::size_t> part_of(n, 0);
  for (std::size_t r = 0; r < n; ++r)
    if (depth[r] % 2 == 0) {
      part_of[r] = parts.size();
      parts.push_back({oriented(rings[r], true)});
    }
  for (std::size_t r = 0; r < n; ++r) {
    if (depth[r] % 2 == 0) continue;
    std::size_t best = n;
    double best_area = 1e300;
    for (std::size_t o = 0; o < n; ++o)
      if (depth[o] % 2 == 0 && depth[o] == depth[r] - 1 &&
          Domain::polygon({rings[o]}).contains(rings[r][0]) &&
          std::abs(signed_area(rings[o])) < best_area) {
        best = o;
        best_area = std::abs(signed_area(rings[o]));
      }
    if (best < n) parts[part_of[best]].push_back(oriented(rings[r], false));
  }
  return parts;
}

}  // namespace demdfn
