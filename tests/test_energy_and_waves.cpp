// Undamped dynamics: energy conservation in a bonded lattice and the wave speed of a chain.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/rng.hpp"
#include "model_fixtures.hpp"

namespace demdfn {
namespace {

TEST(Energy, UndampedBondedLatticeConservesTotalEnergy) {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.02, 0.02, 0.5e-3);
  c.material.bond.tensile_strength = c.material.bond.cohesion = 1e15;  // elastic only
  Model m = build_model(c);
  Rng rng(7);
  for (std::size_t p = 0; p < m.particles.size(); ++p) {
    m.particles.vx[p] = rng.uniform(-1e-3, 1e-3);
    m.particles.vy[p] = rng.uniform(-1e-3, 1e-3);
    m.particles.omega[p] = rng.uniform(-1.0, 1.0);
  }
  // Leapfrog velocities live at half steps: the energy at time t uses the strain at x(t)
  // and the mean of the velocities before and after t.
  auto synchronous_energy = [&]() {
    m.compute_forces();
    const EnergyLedger e = m.energy();
    const auto vx0 = m.particles.vx, vy0 = m.particles.vy, om0 = m.particles.omega;
    m.advance();
    double kinetic = 0.0;
    for (std::size_t p = 0; p < m.particles.size(); ++p) {
      const double vx = 0.5 * (vx0[p] + m.particles.vx[p]), vy = 0.5 * (vy0[p] + m.particles.vy[p]);
      const double om = 0.5 * (om0[p] + m.particles.omega[p]);
      kinetic +=
          0.5 * (m.particles.mass[p] * (vx * vx + vy * vy) + m.particles.inertia[p] * om * om);
    }
    return kinetic + e.bond_strain + e.contact_strain;
  };
  // The scheme conserves a shadow energy offset from the true one by O(dt^2) (about 3 % at
  // safety 0.8 for these velocities, set once in the first steps); what must not happen is
  // a drift. Reference: the energy after the first 100 steps.
  m.run(100);
  const double e0 = synchronous_energy();
  double worst = 0.0, first = 0.0, last = 0.0;
  for (int block = 0; block < 40; ++block) {
    m.run(100);
    const double err = (synchronous_energy() - e0) / e0;
    worst = std::max(worst, std::abs(err));
    if (block < 10) first += err / 10.0;
    if (block >= 30) last += err / 10.0;
  }
  // Reached: about 0.3 % fluctuation and no measurable drift over 4,000 steps.
  EXPECT_LT(worst, 0.01) << "relative energy error " << worst;
  EXPECT_LT(std::abs(last - first), 0.002) << "energy drift " << last - first;
  std::printf("undamped lattice: worst relative energy error %.3g, drift %.3g over 4000 steps\n",
              worst, last - first);
  EXPECT_EQ(m.bonds.intact_count(), m.bonds.size());
}

// Chain of N free disks between two fixed ones; fundamental mode of a fixed-fixed chain:
// omega_1 = 2 sqrt(k/m) sin(pi / (2 (N + 1))). Phase speed c = omega_1 L / pi with
// L = (N + 1) a, whose long-wave limit is the P-wave speed a sqrt(k/m).
TEST(Waves, ChainFundamentalModeMatchesDispersionRelation) {
  const int n_free = 60;
  const double r = 1e-3, a = 2.0 * r, kn = 1e7, ks = 4e6;
  Model m;
  for (int k = 0; k < n_free + 2; ++k) m.particles.add(a * k, 0.0, r, 2650.0, 1.0);
  for (int k = 0; k + 1 < n_free + 2; ++k) {
    const double area = 2.0 * r, inertia = 2.0 * r * r * r / 3.0;
    m.bonds.add(k, k + 1, a, kn, ks, kn / area * inertia, area, r, inertia, 1e15, 1e15);
  }
  m.bonds.build_incidence(m.particles.size());
  m.particles.fixed.front() = m.particles.fixed.back() = kFixAll;
  m.damping = 0.0;
  m.skin = 0.1 * r;
  const double mass = m.particles.mass[0];
  const double omega_exact =
      2.0 * std::sqrt(kn / mass) * std::sin(std::numbers::pi / (2.0 * (n_free + 1)));
  const double period = 2.0 * std::numbers::pi / omega_exact;
  m.time_step = period / 4000.0;
  const double amp = 1e-7;
  for (int k = 1; k <= n_free; ++k)
    m.particles.x[k] += amp * std::sin(std::numbers::pi * k / (n_free + 1));
  const int mid = (n_free + 1) / 2;
  const double x_rest = a * mid;
  // First zero crossing of the middle disk's displacement: a quarter period.
  double prev = m.particles.x[mid] - x_rest, t_prev = 0.0;
  double t_quarter = -1.0;
  for (int s = 0; s < 4000; ++s) {
    m.step();
    const double u = m.particles.x[mid] - x_rest;
    if (prev > 0.0 && u <= 0.0) {
      t_quarter = t_prev + (m.time - t_prev) * prev / (prev - u);
      break;
    }
    prev = u;
    t_prev = m.time;
  }
  ASSERT_GT(t_quarter, 0.0);
  const double omega_measured = std::numbers::pi / (2.0 * t_quarter);
  EXPECT_NEAR(omega_measured / omega_exact, 1.0, 1e-3);
  const double length = a * (n_free + 1);
  const double c_measured = omega_measured * length / std::numbers::pi;
  const double c_p = a * std::sqrt(kn / mass);
  // Dispersion makes the discrete fundamental slower by sinc(pi / (2(N+1))): ~0.03 % here.
  EXPECT_NEAR(c_measured / c_p, 1.0, 2e-3);
}

}  // namespace
}  // namespace demdfn
