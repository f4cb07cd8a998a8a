// Fractures, fracture sets and domains: geometry helpers and validation.
#include "dfn/fracture.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dfn/segment_geometry.hpp"

namespace demdfn {

namespace {

double ring_signed_area(const std::vector<Vec2>& ring) {
  double s = 0.0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2 a = ring[k] - ring[0], b = ring[(k + 1) % ring.size()] - ring[0];
    s += cross(a, b);
  }
  return 0.5 * s;
}

// Even-odd ray crossing; points on an edge count as inside (the region is closed).
bool rings_contain(const std::vector<std::vector<Vec2>>& rings, Vec2 p) {
  bool inside = false;
  for (const auto& ring : rings) {
    for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
      const Vec2 a = ring[j], b = ring[k];
      if (orient2d(a, b, p) == 0 && p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) &&
          p.y >= std::min(a.y, b.y) && p.y <= std::max(a.y, b.y))
        return true;
      if ((a.y > p.y) != (b.y > p.y)) {
        // The edge straddles the horizontal line through p: is the crossing right of p?
        const int o = orient2d(a, b, p);
        if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
      }
    }
  }
  return inside;
}

}  // namespace

void Box::add(Vec2 p) {
  x0 = std::min(x0, p.x);
  y0 = std::min(y0, p.y);
  x1 = std::max(x1, p.x);
  y1 = std::max(y1, p.y);
}

void Box::add(const Box& b) {
  if (b.empty()) return;
  add(Vec2{b.x0, b.y0});
  add(Vec2{b.x1, b.y1});
}

Domain Domain::rectangle(double x0, double y0, double x1, double y1) {
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1)))
    throw Error("domain: rectangle corners must be finite numbers");
  if (!(x1 > x0) || !(y1 > y0))
    throw Error(
        fmt::format("domain: rectangle [{}, {}] x [{}, {}] is empty: give x0 < x1 and "
                    "y0 < y1",
                    x0, x1, y0, y1));
  Domain d;
  d.shape = Shape::rectangle;
  d.x0 = x0;
  d.y0 = y0;
  d.x1 = x1;
  d.y1 = y1;
  return d;
}

Domain Domain::circle(Vec2 centre, double radius) {
  if (!(std::isfinite(centre.x) && std::isfinite(centre.y)))
    throw Error("domain: circle centre must be finite numbers");
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw Error(fmt::format("domain: circle radius {} must be positive and finite", radius));
  Domain d;
  d.shape = Shape::circle;
  d.centre = centre;
  d.radius = radius;
  return d;
}

Domain Domain::polygon(std::vector<std::vector<Vec2>> rings) {
  Domain d;
  d.shape = Shape::polygon;
  Box b;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    auto& ring = rings[r];
    for (Vec2 p : ring)
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw Error(fmt::format("domain: polygon ring {} has a non-finite coordinate", r + 1));
    if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    std::vector<Vec2> distinct;
    for (Vec2 p : ring)
      if (distinct.empty() || !(p == distinct.back())) distinct.push_back(p);
    if (distinct.size() > 1 && distinct.front() == distinct.back()) distinct.pop_back();
    if (distinct.size() < 3 || ring_signed_area(distinct) == 0.0)
      throw Error(fmt::format(
          "domain: polygon ring {} has no area ({} distinct points); a ring needs at least "
          "three points not on one line",
          r + 1, distinct.size()));
    ring = std::move(distinct);
    for (Vec2 p : ring) b.add(p);
  }
  if (rings.empty()) throw Error("domain: a polygon needs at least one ring");
  d.rings = std::move(rings);
  d.x0 = b.x0;
  d.y0 = b.y0;
  d.x1 = b.x1;
  d.y1 = b.y1;
  if (!(d.area() > 0.0)) throw Error("domain: the polygon's holes cover all of it (no area)");
  return d;
}

double Domain::area() const {
  switch (shape) {
    case Shape::rectangle:
      return (x1 - x0) * (y1 - y0);
    case Shape::circle:
      return std::numbers::pi * radius * radius;
    case Shape::polygon:
      break;
  }
  // Even-odd rule: a ring inside an odd number of other rings is a hole.
  double a = 0.0;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    int depth = 0;
    for (std::size_t o = 0; o < rings.size(); ++o)
      if (o != r && rings_contain({rings[o]}, rings[r][0])) ++depth;
    a += (depth % 2 ? -1.0 : 1.0) * std::abs(ring_signed_area(rings[r]));
  }
  return a;
}

Box Domain::bounds() const {
  if (shape == Shape::circle)
    return Box{centre.x - radius, centre.y - radius, centre.x + radius, centre.y + radius};
  return Box{x0, y0, x1, y1};
}

double Domain::size() const {
  return shape == Shape::circle ? 2.0 * radius : std::min(x1 - x0, y1 - y0);
}

Vec2 Domain::middle() const {
  return shape == Shape::circle ? centre : Vec2{0.5 * (x0 + x1), 0.5 * (y0 + y1)};
}

bool Domain::contains(Vec2 p) const {
  switch (shape) {
    case Shape::rectangle:
      return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
    case Shape::circle: {
      const double dx = p.x - centre.x, dy = p.y - centre.y;
      return dx * dx + dy * dy <= radius * radius;
    }
    case Shape::polygon:
      break;
  }
  if (p.x < x0 || p.x > x1 || p.y < y0 || p.y > y1) return false;
  return rings_contain(rings, p);
}

double Domain::boundary_distance(Vec2 p) const {
  switch (shape) {
    case Shape::rectangle: {
      if (contains(p)) return std::min(std::min(p.x - x0, x1 - p.x), std::min(p.y - y0, y1 - p.y));
      const double dx = std::max({x0 - p.x, 0.0, p.x - x1}),
                   dy = std::max({y0 - p.y, 0.0, p.y - y1});
      return std::hypot(dx, dy);
    }
    case Shape::circle:
      return std::abs(norm(p - centre) - radius);
    case Shape::polygon:
      break;
  }
  double d = 1e300;
  for (const auto& ring : rings)
    for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++)
      d = std::min(d, point_segment_distance(p, ring[j], ring[k]));
  return d;
}

bool Domain::contains_disc(Vec2 c, double r) const {
  switch (shape) {
    case Shape::rectangle:
      return c.x - r >= x0 && c.x + r <= x1 && c.y - r >= y0 && c.y + r <= y1;
    case Shape::circle:
      return std::hypot(c.x - centre.x, c.y - centre.y) + r <= radius;
    case Shape::polygon:
      break;
  }
  return contains(c) && boundary_distance(c) >= r;
}

Domain Domain::grown(double margin) const {
  switch (shape) {
    case Shape::rectangle:
      return rectangle(x0 - margin, y0 - margin, x1 + margin, y1 + margin);
    case Shape::circle:
      return circle(centre, radius + margin);
    case Shape::polygon:
      break;
  }
  throw Error(
      "domain: a polygon area cannot be grown by a margin; generate in a rectangle or a "
      "circle");
}

std::string Domain::describe() const {
  switch (shape) {
    case Shape::rectangle:
      return fmt::format("rectangle [{}, {}] x [{}, {}]", x0, x1, y0, y1);
    case Shape::circle:
      return fmt::format("circle centre ({}, {}) radius {}", centre.x, centre.y, radius);
    case Shape::polygon:
      break;
  }
  std::size_t vertices = 0;
  for (const auto& r : rings) vertices += r.size();
  return fmt::format("polygon of {} ring{} ({} vertices) in [{}, {}] x [{}, {}]", rings.size(),
                     rings.size() == 1 ? "" : "s", vertices, x0, x1, y0, y1);
}

double Fracture::length() const {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) s += norm(points[k + 1] - points[k]);
  return s;
}

Box Fracture::bounds() const {
  Box b;
  for (Vec2 p : points) b.add(p);
  return b;
}

const char* to_string(YAxis axis) {
  return axis == YAxis::up ? "up" : "down";
}

double axial_deg(double angle_deg) {
  double a = std::fmod(angle_deg, 180.0);
  if (a < 0.0) a += 180.0;
  if (a >= 180.0) a -= 180.0;  // fmod rounding of tiny negatives
  return a;
}

double Fracture::orientation_deg() const {
  if (points.size() < 2) return 0.0;
  const Vec2 d = points.back() - points.front();
  return axial_deg(std::atan2(d.y, d.x) * 180.0 / std::numbers::pi);
}

Vec2 Fracture::midpoint() const {
  if (points.empty()) return {};
  const double half = 0.5 * length();
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double l = norm(points[k + 1] - points[k]);
    if (s + l >= half && l > 0.0) return points[k] + ((half - s) / l) * (points[k + 1] - points[k]);
    s += l;
  }
  return points.back();
}

Fracture make_segment_fracture(Vec2 centre, double length, double dip_deg, std::int64_t id,
                               std::int32_t set) {
  const double a = dip_deg * std::numbers::pi / 180.0;
  const Vec2 half{0.5 * length * std::cos(a), 0.5 * length * std::sin(a)};
  Fracture f;
  f.id = id;
  f.set = set;
  f.points = {centre - half, centre + half};
  return f;
}

std::size_t FractureSet::segment_count() const {
  std::size_t n = 0;
  for (const auto& f : fractures) n += f.segment_count();
  return n;
}

double FractureSet::total_length() const {
  double s = 0.0;
  for (const auto& f : fractures) s += f.length();
  return s;
}

Box FractureSet::bounds() const {
  Box b;
  for (const auto& f : fractures) b.add(f.bounds());
  return b;
}

void FractureSet::validate(const std::string& context) const {
  for (std::size_t k = 0; k < fractures.size(); ++k) {
    const Fracture& f = fractures[k];
    if (f.points.size() < 2)
      throw Error(
          fmt::format("{}: fracture {} (id {}) has {} point(s); a fracture needs at least "
                      "two points",
                      context, k, f.id, f.points.size()));
    for (Vec2 p : f.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw Error(
            fmt::format("{}: fracture {} (id {}) has a non-finite coordinate", context, k, f.id));
  }
}

void FractureSet::append(const FractureSet& other) {
  fractures.insert(fractures.end(), other.fractures.begin(), other.fractures.end());
  if (!domain) domain = other.domain;
}

}  // namespace demdfn
