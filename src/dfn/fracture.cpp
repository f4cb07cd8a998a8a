// Fractures, fracture sets and domains: geometry helpers and validation.
#include "dfn/fracture.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace demdfn {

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

double Domain::area() const {
  return shape == Shape::rectangle ? (x1 - x0) * (y1 - y0) : std::numbers::pi * radius * radius;
}

Box Domain::bounds() const {
  if (shape == Shape::rectangle) return Box{x0, y0, x1, y1};
  return Box{centre.x - radius, centre.y - radius, centre.x + radius, centre.y + radius};
}

double Domain::size() const {
  return shape == Shape::rectangle ? std::min(x1 - x0, y1 - y0) : 2.0 * radius;
}

Vec2 Domain::middle() const {
  return shape == Shape::rectangle ? Vec2{0.5 * (x0 + x1), 0.5 * (y0 + y1)} : centre;
}

bool Domain::contains(Vec2 p) const {
  if (shape == Shape::rectangle) return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
  const double dx = p.x - centre.x, dy = p.y - centre.y;
  return dx * dx + dy * dy <= radius * radius;
}

bool Domain::contains_disc(Vec2 c, double r) const {
  if (shape == Shape::rectangle)
    return c.x - r >= x0 && c.x + r <= x1 && c.y - r >= y0 && c.y + r <= y1;
  return std::hypot(c.x - centre.x, c.y - centre.y) + r <= radius;
}

Domain Domain::grown(double margin) const {
  if (shape == Shape::rectangle)
    return rectangle(x0 - margin, y0 - margin, x1 + margin, y1 + margin);
  return circle(centre, radius + margin);
}

std::string Domain::describe() const {
  if (shape == Shape::rectangle)
    return fmt::format("rectangle [{}, {}] x [{}, {}]", x0, x1, y0, y1);
  return fmt::format("circle centre ({}, {}) radius {}", centre.x, centre.y, radius);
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
