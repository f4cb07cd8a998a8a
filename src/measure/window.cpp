// Circular measurement windows: members, coordination value, porosity, average stress.
#include "measure/window.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

namespace demdfn {

double disk_circle_intersection_area(double r, double big_r, double d) {
  if (r <= 0.0 || big_r <= 0.0) return 0.0;
  if (d >= r + big_r) return 0.0;
  const double small = std::min(r, big_r);
  if (d <= std::abs(big_r - r)) return std::numbers::pi * small * small;
  const double ca = std::clamp((d * d + r * r - big_r * big_r) / (2.0 * d * r), -1.0, 1.0);
  const double cb = std::clamp((d * d + big_r * big_r - r * r) / (2.0 * d * big_r), -1.0, 1.0);
  const double k = (-d + r + big_r) * (d + r - big_r) * (d - r + big_r) * (d + r + big_r);
  return r * r * std::acos(ca) + big_r * big_r * std::acos(cb) - 0.5 * std::sqrt(std::max(k, 0.0));
}

namespace {

void add_share(std::array<double, 4>& s, double fx, double fy, double lx, double ly, double w) {
  s[0] += w * fx * lx;
  s[1] += w * fx * ly;
  s[2] += w * fy * lx;
  s[3] += w * fy * ly;
}

Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

}  // namespace

WindowMeasurer::WindowMeasurer(const StateView& model, const WindowOptions& options)
    : model_(model), options_(options), counts_(contact_counts(model, options.rule)) {
  const ParticleStore& p = model.particles;
  const std::size_t n = p.size();
  stress_.assign(n, {0.0, 0.0, 0.0, 0.0});
  const BondStore& b = model.bonds;
  for (std::size_t k = 0; k < b.size() && k < b.force.size(); ++k) {
    if (b.state[k] != BondState::intact) continue;
    const auto i = b.i[k], j = b.j[k];
    const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i];
    add_share(stress_[i], b.force[k].fx, b.force[k].fy, lx, ly, 0.5);
    add_share(stress_[j], b.force[k].fx, b.force[k].fy, lx, ly, 0.5);
  }
  const ContactList& c = model.contacts;
  for (std::size_t k = 0; k < c.i.size() && k < c.force.size(); ++k) {
    const auto i = c.i[k], j = c.j[k];
    const double lx = p.x[j] - p.x[i], ly = p.y[j] - p.y[i];
    add_share(stress_[i], c.force[k].fx, c.force[k].fy, lx, ly, 0.5);
    add_share(stress_[j], c.force[k].fx, c.force[k].fy, lx, ly, 0.5);
  }
  const WallContactList& w = model.wall_contacts;
  for (std::size_t k = 0; k < w.size() && k < w.force_x.size(); ++k) {
    const auto q = w.particle[k];
    const Wall& wall = model.walls[static_cast<std::size_t>(w.wall[k])];
    const Vec2 centre{p.x[q], p.y[q]};
    const Vec2 l = closest_on_segment(centre, wall.p1, wall.p2) - centre;
    add_share(stress_[q], w.force_x[k], w.force_y[k], l.x, l.y, -1.0);
  }
  for (double r : p.radius) max_radius_ = std::max(max_radius_, r);
  grid_.build(p.x, p.y, std::max(2.0 * max_radius_, 1e-300));
  const auto order = grid_.order();
  cell_x_.resize(order.size());
  cell_y_.resize(order.size());
  cell_counts_.resize(order.size());
  for (std::size_t s = 0; s < order.size(); ++s) {
    cell_x_[s] = p.x[order[s]];
    cell_y_[s] = p.y[order[s]];
    cell_counts_[s] = counts_[order[s]];
  }
}

std::vector<std::uint32_t> WindowMeasurer::members(const WindowCircle& circle) const {
  std::vector<std::uint32_t> out;
  if (model_.particles.size() == 0) return out;
  grid_.query_disc(model_.particles.x, model_.particles.y, circle.centre.x, circle.centre.y,
                   circle.radius, out);
  return out;
}

WindowMeasurement WindowMeasurer::measure_value(const WindowCircle& circle) const {
  if (!(circle.radius > 0.0)) throw Error("measurement window: radius must be positive");
  WindowMeasurement m;
  m.circle = circle;
  const double cx = circle.centre.x, cy = circle.centre.y, r2 = circle.radius * circle.radius;
  if (!cell_x_.empty())
    grid_.for_each_row_span(cx, cy, circle.radius, [&](std::uint32_t first, std::uint32_t last) {
      for (std::uint32_t s = first; s < last; ++s) {
        const double dx = cell_x_[s] - cx, dy = cell_y_[s] - cy;
        if (dx * dx + dy * dy <= r2) m.tally.add(cell_counts_[s]);
      }
    });
  const auto v = m.tally.value(options_.form);
  m.defined = v.has_value();
  m.value = v.value_or(std::numeric_limits<double>::quiet_NaN());
  m.solid_area = m.porosity = std::numeric_limits<double>::quiet_NaN();
  return m;
}

WindowMeasurement WindowMeasurer::measure(const WindowCircle& circle) const {
  if (!(circle.radius > 0.0)) throw Error("measurement window: radius must be positive");
  WindowMeasurement m;
  m.circle = circle;
  const std::vector<std::uint32_t> inside = members(circle);
  m.tally = tally_counts(counts_, inside);
  const auto v = m.tally.value(options_.form);
  m.defined = v.has_value();
  m.value = v.value_or(std::numeric_limits<double>::quiet_NaN());

  const ParticleStore& p = model_.particles;
  std::vector<std::uint32_t> near;
  if (p.size() > 0)
    grid_.query_disc(p.x, p.y, circle.centre.x, circle.centre.y, circle.radius + max_radius_, near);
  for (std::uint32_t k : near) {
    const double d = std::hypot(p.x[k] - circle.centre.x, p.y[k] - circle.centre.y);
    m.solid_area += disk_circle_intersection_area(p.radius[k], circle.radius, d);
  }
  const double area = std::numbers::pi * circle.radius * circle.radius;
  m.porosity = 1.0 - m.solid_area / area;
  const double volume = area * model_.thickness;
  for (std::uint32_t k : inside)
    for (int a = 0; a < 4; ++a) m.stress[a] += stress_[k][a] / volume;
  return m;
}

}  // namespace demdfn
