#include "particles/particle_store.hpp"

#include <algorithm>
#include <numbers>

namespace demdfn {

std::size_t ParticleStore::add(double px, double py, double r, double density, double thickness) {
  const double m = density * std::numbers::pi * r * r * thickness;
  const double inertia_value = 0.5 * m * r * r;
  x.push_back(px);
  y.push_back(py);
  theta.push_back(0.0);
  vx.push_back(0.0);
  vy.push_back(0.0);
  omega.push_back(0.0);
  fx.push_back(0.0);
  fy.push_back(0.0);
  torque.push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(inertia_value);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / inertia_value);
  fixed.push_back(0);
  type.push_back(ParticleType::regular);
  group.push_back(-1);
  return x.size() - 1;
}

void ParticleStore::clear_forces() {
  std::fill(fx.begin(), fx.end(), 0.0);
  std::fill(fy.begin(), fy.end(), 0.0);
  std::fill(torque.begin(), torque.end(), 0.0);
}

double ParticleStore::total_mass() const {
  double sum = 0.0;
  for (double m : mass) sum += m;
  return sum;
}

double mean_radius(const ParticleStore& particles) {
  if (particles.size() == 0) return 0.0;
  double s = 0.0;
  for (double r : particles.radius) s += r;
  return s / static_cast<double>(particles.size());
}

}  // namespace demdfn
