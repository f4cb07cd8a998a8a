#include "solver/relaxed_packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "particles/packing_estimate.hpp"
#include "solver/model.hpp"

namespace demdfn {

Packing polydisperse_packing(const SampleParams& s, double mean_radius, double ratio,
                             std::uint64_t seed) {
  if (!(ratio >= 1.0)) throw Error("packing: radius_ratio must be >= 1");
  const double r_min = 2.0 * mean_radius / (1.0 + ratio);
  const double r_max = ratio * r_min;
  require_room(s, r_max);
  const double w = sample_width(s), h = sample_height(s);
  const bool disc = s.shape == SampleParams::Shape::disc;
  const std::size_t count = polydisperse_count(sample_area(s), mean_radius, ratio);

  Rng rng(seed);
  Model m;
  m.thickness = 1.0;
  m.damping = 0.7;
  m.contact_friction = 0.0;
  m.contact_stiffness.by_modulus = false;
  m.contact_stiffness.normal = 1e8;
  m.contact_stiffness.shear = 1e8;
  std::vector<double> final_r(count);
  for (std::size_t k = 0; k < count; ++k) {
    final_r[k] = rng.uniform(r_min, r_max);
    double x, y;
    do {
      x = rng.uniform(r_max, w - r_max);
      y = rng.uniform(r_max, h - r_max);
    } while (disc && std::hypot(x - 0.5 * w, y - 0.5 * h) > 0.5 * w - r_max);
    m.particles.add(x, y, final_r[k], 1000.0, 1.0);
  }
  // Confining walls: the rectangle's sides, or a 96-gon circumscribing the disc.
  auto add_wall = [&](Vec2 a, Vec2 b) {
    Wall wall;
    wall.p1 = a;
    wall.p2 = b;
    m.walls.push_back(wall);
  };
  if (disc) {
    const int sides = 96;
    const double c = 0.5 * w, rw = c / std::cos(std::numbers::pi / sides);
    for (int k = 0; k < sides; ++k) {
      const double a0 = 2.0 * std::numbers::pi * k / sides,
                   a1 = 2.0 * std::numbers::pi * (k + 1) / sides;
      add_wall({c + rw * std::cos(a0), c + rw * std::sin(a0)},
               {c + rw * std::cos(a1), c + rw * std::sin(a1)});
    }
  } else {
    add_wall({0, 0}, {w, 0});
    add_wall({w, 0}, {w, h});
    add_wall({w, h}, {0, h});
    add_wall({0, h}, {0, 0});
  }
  // Grow radii from half size to full size while relaxing, then settle.
  const double kn = m.contact_stiffness.normal;
  double min_mass = 1e300;
  auto set_radii = [&](double scale) {
    for (std::size_t k = 0; k < count; ++k) {
      const double r = final_r[k] * scale;
      m.set_disk(k, r, 1000.0 * std::numbers::pi * r * r);
    }
  };
  set_radii(1.0);
  for (double mass : m.particles.mass) min_mass = std::min(min_mass, mass);
  m.time_step = 0.2 * std::sqrt(min_mass / (6.0 * kn));
  m.skin = 0.2 * r_min;
  const int stages = 40;
  for (int stage = 0; stage <= stages; ++stage) {
    set_radii(0.5 + 0.5 * stage / stages);
    m.run(stage == stages ? 2000 : 150);
    for (std::size_t k = 0; k < count; ++k)
      m.particles.vx[k] = m.particles.vy[k] = m.particles.omega[k] = 0.0;
  }
  Packing p;
  p.x.assign(m.particles.x.begin(), m.particles.x.end());
  p.y.assign(m.particles.y.begin(), m.particles.y.end());
  p.r = final_r;
  return p;
}

Packing make_packing(const SampleParams& sample, const PackingParams& packing) {
  switch (packing.kind) {
    case PackingParams::Kind::hexagonal:
      return hexagonal_packing(sample, packing.radius);
    case PackingParams::Kind::square:
      return square_packing(sample, packing.radius);
    case PackingParams::Kind::polydisperse:
      return polydisperse_packing(sample, packing.radius, packing.radius_ratio, packing.seed);
  }
  throw Error("packing: unknown packing type");
}

}  // namespace demdfn
