// Truncation of fractures at a rectangle (Liang-Barsky), a circle (quadratic roots) or a
// polygon (the segment split where it crosses the rings, each part tested at its middle).
#include "dfn/clip.hpp"

#include <algorithm>
#include <cmath>

#include "dfn/segment_geometry.hpp"

namespace demdfn {

namespace {

std::vector<std::array<double, 2>> polygon_intervals(Vec2 a, Vec2 b, const Domain& domain) {
  std::vector<double> cuts{0.0, 1.0};
  for (const auto& ring : domain.rings)
    for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
      const SegmentIntersection s = intersect_segments(a, b, ring[j], ring[k]);
      if (s.kind == IntersectionKind::crossing || s.kind == IntersectionKind::touching)
        cuts.push_back(std::clamp(s.t, 0.0, 1.0));
      else if (s.kind == IntersectionKind::overlap) {
        // Along an edge: the overlap's ends, as parameters of ab.
        const Vec2 d = b - a;
        const double dd = dot(d, d);
        if (dd > 0.0) {
          cuts.push_back(std::clamp(dot(s.point - a, d) / dd, 0.0, 1.0));
          cuts.push_back(std::clamp(dot(s.point2 - a, d) / dd, 0.0, 1.0));
        }
      }
    }
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::array<double, 2>> out;
  if (a == b) {
    if (domain.contains(a)) out.push_back({0.0, 1.0});
    return out;
  }
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double t0 = cuts[k], t1 = cuts[k + 1];
    if (!(t1 > t0)) continue;
    if (!domain.contains(a + (0.5 * (t0 + t1)) * (b - a))) continue;
    if (!out.empty() && out.back()[1] == t0)
      out.back()[1] = t1;
    else
      out.push_back({t0, t1});
  }
  return out;
}

}  // namespace

std::vector<std::array<double, 2>> segment_intervals(Vec2 a, Vec2 b, const Domain& domain) {
  if (domain.shape == Domain::Shape::polygon) return polygon_intervals(a, b, domain);
  double t0, t1;
  if (!clip_segment(a, b, domain, t0, t1)) return {};
  return {{t0, t1}};
}

bool clip_segment(Vec2 a, Vec2 b, const Domain& domain, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Vec2 d = b - a;
  if (domain.shape == Domain::Shape::polygon) {
    const auto parts = polygon_intervals(a, b, domain);
    if (parts.empty()) return false;
    t0 = parts.front()[0];
    t1 = parts.back()[1];
    return true;
  }
  if (domain.shape == Domain::Shape::rectangle) {
    const double p[4] = {-d.x, d.x, -d.y, d.y};
    const double q[4] = {a.x - domain.x0, domain.x1 - a.x, a.y - domain.y0, domain.y1 - a.y};
    for (int k = 0; k < 4; ++k) {
      if (p[k] == 0.0) {
        if (q[k] < 0.0) return false;  // parallel to and outside this side
        continue;
      }
      const double r = q[k] / p[k];
      if (p[k] < 0.0) {
        if (r > t1) return false;
        t0 = std::max(t0, r);
      } else {
        if (r < t0) return false;
        t1 = std::min(t1, r);
      }
    }
    return t0 <= t1;
  }
  const Vec2 f = a - domain.centre;
  const double A = dot(d, d), B = 2.0 * dot(d, f);
  const double C = dot(f, f) - domain.radius * domain.radius;
  if (!(A > 0.0)) return C <= 0.0;  // a point
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  const double q = -0.5 * (B + (B >= 0.0 ? s : -s));
  double r1 = q / A, r2 = (q != 0.0) ? C / q : r1;
  if (r1 > r2) std::swap(r1, r2);
  t0 = std::max(0.0, r1);
  t1 = std::min(1.0, r2);
  return t0 <= t1;
}

std::vector<Fracture> clip_fracture(const Fracture& f, const Domain& domain,
                                    std::int64_t& next_id) {
  std::vector<Fracture> pieces;
  Fracture current;
  bool open = false;
  auto close = [&]() {
    if (open && current.points.size() >= 2 && current.length() > 0.0) {
      current.id = pieces.empty() ? f.id : next_id++;
      pieces.push_back(current);
    }
    open = false;
  };
  for (std::size_t k = 0; k + 1 < f.points.size(); ++k) {
    const Vec2 a = f.points[k], b = f.points[k + 1];
    const auto parts = segment_intervals(a, b, domain);
    if (parts.empty()) close();
    for (const auto& [t0, t1] : parts) {
      const Vec2 pa = (t0 <= 0.0) ? a : a + t0 * (b - a);
      const Vec2 pb = (t1 >= 1.0) ? b : a + t1 * (b - a);
      if (!open || t0 > 0.0) {
        close();
        current = Fracture{};
        current.set = f.set;
        current.aperture = f.aperture;
        current.name = f.name;
        current.points = {pa};
        open = true;
      }
      current.points.push_back(pb);
      if (t1 < 1.0) close();
    }
  }
  close();
  return pieces;
}

double length_inside(const Fracture& f, const Domain& domain) {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < f.points.size(); ++k)
    for (const auto& [t0, t1] : segment_intervals(f.points[k], f.points[k + 1], domain))
      s += (t1 - t0) * norm(f.points[k + 1] - f.points[k]);
  return s;
}

FractureSet clip_to_domain(const FractureSet& set, const Domain& domain) {
  std::int64_t next_id = 0;
  for (const auto& f : set.fractures) next_id = std::max(next_id, f.id + 1);
  FractureSet out;
  out.domain = domain;
  for (const auto& f : set.fractures)
    for (auto& piece : clip_fracture(f, domain, next_id)) out.fractures.push_back(std::move(piece));
  return out;
}

}  // namespace demdfn
