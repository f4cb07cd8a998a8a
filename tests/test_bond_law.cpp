// Two bonded disks: the parallel-bond law against closed forms.
#include <gtest/gtest.h>

#include <numbers>

#include "model_fixtures.hpp"

namespace demdfn {
namespace {

constexpr double r = 1e-3, kn = 2e7, ks = 8e6;

TEST(BondLaw, NormalForceIsStiffnessTimesStretch) {
  Model m = testing::two_bonded_disks(r, kn, ks, 1e12, 1e12);
  const double stretch = 1e-7;
  m.particles.x[1] += stretch;
  m.compute_forces();
  // Rounding of the centre distance (2e-3 m) limits the relative accuracy to ~1e-16 * 2e-3 / 1e-7.
  EXPECT_NEAR(m.bonds.fn[0], kn * stretch, 1e-9 * kn * stretch);
  // Tension pulls disk 0 towards +x and disk 1 towards -x: equal and opposite.
  EXPECT_NEAR(m.particles.fx[0], kn * stretch, 1e-9);
  EXPECT_DOUBLE_EQ(m.particles.fx[1], -m.particles.fx[0]);
  EXPECT_DOUBLE_EQ(m.particles.fy[0], 0.0);
  EXPECT_DOUBLE_EQ(m.particles.torque[0], 0.0);
}

TEST(BondLaw, ShearForceIsStiffnessTimesSlidingAndGivesTorques) {
  Model m = testing::two_bonded_disks(r, kn, ks, 1e12, 1e12);
  // Disk 1 slides up by vy * dt in one step.
  const double vy = 1e-2;
  m.particles.vy[1] = vy;
  m.compute_forces();
  const double slide = vy * m.time_step;
  EXPECT_NEAR(m.bonds.fs[0], ks * slide, 1e-12 * ks * slide);
  EXPECT_NEAR(m.particles.fy[0], ks * slide, 1e-12 * ks * slide);
  EXPECT_DOUBLE_EQ(m.particles.fy[1], -m.particles.fy[0]);
  // Shear acts at the contact point, r from each centre: equal torques r * Fs on both.
  EXPECT_NEAR(m.particles.torque[0], r * ks * slide, 1e-12 * r * ks * slide);
  EXPECT_NEAR(m.particles.torque[1], r * ks * slide, 1e-12 * r * ks * slide);
  // Total angular momentum balance about the origin: sum of torques + moment of forces = 0.
  const double moment_of_forces = m.particles.x[1] * m.particles.fy[1];
  EXPECT_NEAR(m.particles.torque[0] + m.particles.torque[1] + moment_of_forces, 0.0, 1e-18);
}

TEST(BondLaw, MomentFromRelativeRotation) {
  Model m = testing::two_bonded_disks(r, kn, ks, 1e12, 1e12);
  // Opposite spins of equal magnitude: no sliding at the contact point, pure bending.
  const double omega = 1.0;
  m.particles.omega[0] = -omega;
  m.particles.omega[1] = omega;
  m.compute_forces();
  const double kb = m.bonds.kb[0];
  // Rolling without slip? arms are r: slip = (-w1 r - w0 r) dt = 0 here.
  EXPECT_NEAR(m.bonds.fs[0], 0.0, 1e-20);
  EXPECT_NEAR(m.bonds.moment[0], kb * 2.0 * omega * m.time_step, 1e-12 * kb * omega * m.time_step);
  EXPECT_DOUBLE_EQ(m.particles.torque[0], -m.particles.torque[1]);
  EXPECT_GT(m.particles.torque[0], 0.0);  // disk 0 is turned towards disk 1's rotation
}

TEST(BondLaw, TensileFailureExactlyAtStrength) {
  const double sigma_c = 1e6;
  const double area = 2.0 * r;
  // Stretch at which Fn / A reaches sigma_c.
  const double at_strength = sigma_c * area / kn;
  {
    Model m = testing::two_bonded_disks(r, kn, ks, sigma_c, 1e12);
    m.particles.x[1] += at_strength * (1.0 - 1e-9);
    m.compute_forces();
    EXPECT_EQ(m.bonds.state[0], BondState::intact);
    EXPECT_TRUE(m.cracks.empty());
  }
  {
    Model m = testing::two_bonded_disks(r, kn, ks, sigma_c, 1e12);
    m.particles.x[1] += at_strength * (1.0 + 1e-9);
    m.compute_forces();
    EXPECT_EQ(m.bonds.state[0], BondState::broken_tension);
    ASSERT_EQ(m.cracks.size(), 1u);
    EXPECT_EQ(m.cracks[0].mode, BondState::broken_tension);
    EXPECT_NEAR(m.cracks[0].x, r + 0.5 * at_strength, 1e-7 * r);
    EXPECT_DOUBLE_EQ(m.particles.fx[0], 0.0);  // a broken bond carries nothing
  }
}

TEST(BondLaw, ShearFailureExactlyAtCohesion) {
  const double cohesion = 2e5;
  const double area = 2.0 * r;
  const double slide_at_strength = cohesion * area / ks;
  for (double factor : {1.0 - 1e-9, 1.0 + 1e-9}) {
    Model m = testing::two_bonded_disks(r, kn, ks, 1e12, cohesion);
    m.particles.vy[1] = slide_at_strength * factor / m.time_step;
    m.compute_forces();
    EXPECT_EQ(m.bonds.state[0], factor < 1.0 ? BondState::intact : BondState::broken_shear);
  }
}

TEST(BondLaw, BendingContributesToTensileStress) {
  // sigma = Fn/A + |M| rbar / I: a pure moment breaks the bond when |M| rbar / I = sigma_c.
  const double sigma_c = 1e6;
  Model m0 = testing::two_bonded_disks(r, kn, ks, sigma_c, 1e12);
  const double moment_at_strength = sigma_c * m0.bonds.second_moment[0] / r;
  const double omega_at_strength = moment_at_strength / (m0.bonds.kb[0] * 2.0 * m0.time_step);
  for (double factor : {1.0 - 1e-9, 1.0 + 1e-9}) {
    Model m = testing::two_bonded_disks(r, kn, ks, sigma_c, 1e12);
    m.particles.omega[0] = -omega_at_strength * factor;
    m.particles.omega[1] = omega_at_strength * factor;
    m.compute_forces();
    EXPECT_EQ(m.bonds.state[0], factor < 1.0 ? BondState::intact : BondState::broken_tension);
  }
}

}  // namespace
}  // namespace demdfn
