// Coupling on hand-checkable cases: a horizontal crack through a square lattice, a crack
// through disk centres (the closed-segment rule), touching unbonded pairs, repeated insertion,
// thread-count independence, and the crack-aperture measure.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>

#include "core/error.hpp"
#include "coupling/crack_aperture.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/placements.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

// 10 x 10 square lattice, spacing 1, radius 0.5: 2 * 10 * 9 = 180 bonds.
Model square_lattice() {
  return test::make_model(test::square_disks(10, 10, 1.0, 0.5), 1e-6);
}

FractureSet one_segment(double x1, double y1, double x2, double y2, std::int64_t id = 7) {
  FractureSet s = explicit_segments({{x1, y1, x2, y2}}, id);
  return s;
}

TEST(Coupling, HorizontalCrackRemovesTheVerticalBondsItCrosses) {
  Model m = square_lattice();
  ASSERT_EQ(m.bonds.size(), 180u);
  // y = 4.5 between rows 4 and 5, x in [2.2, 7.8]: columns 3..7 -> 5 vertical bonds.
  const CouplingReport r = couple_fractures(m, one_segment(2.2, 4.5, 7.8, 4.5));
  EXPECT_EQ(r.removed_links, 5u);
  EXPECT_EQ(r.links_tested, 180u);
  EXPECT_EQ(m.bonds.intact_count(), 175u);
  ASSERT_EQ(r.fractures.size(), 1u);
  EXPECT_EQ(r.fractures[0].id, 7);
  EXPECT_EQ(r.fractures[0].removed_links, 5u);
  EXPECT_EQ(r.fractures[0].joint_contacts, 0u);
  EXPECT_EQ(r.fractures[0].joint_particles, 10u);
  EXPECT_EQ(r.joint_particles.size(), 10u);
  ASSERT_EQ(m.joints.size(), 5u);
  EXPECT_TRUE(std::is_sorted(m.joints.keys().begin(), m.joints.keys().end()));
  for (int col = 3; col <= 7; ++col) {
    const int lower = 4 * 10 + col, upper = 5 * 10 + col;
    EXPECT_TRUE(m.is_joint_pair(lower, upper)) << col;
    EXPECT_EQ(m.particles.type[lower], ParticleType::joint);
    EXPECT_EQ(m.particles.type[upper], ParticleType::joint);
  }
  std::size_t joint = 0;
  for (auto t : m.particles.type) joint += t == ParticleType::joint;
  EXPECT_EQ(joint, 10u);
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    const bool vertical_crossed = m.bonds.j[k] - m.bonds.i[k] == 10 && m.bonds.i[k] / 10 == 4 &&
                                  m.bonds.i[k] % 10 >= 3 && m.bonds.i[k] % 10 <= 7;
    EXPECT_EQ(m.bonds.state[k] == BondState::removed, vertical_crossed) << k;
  }
  // Joint pair records: normal of the segment (direction +x turned +90 degrees), insertion
  // distances of the branch lower -> upper.
  ASSERT_EQ(r.joint_pairs.size(), 5u);
  for (const JointPair& jp : r.joint_pairs) {
    EXPECT_EQ(jp.fracture, 0u);
    EXPECT_EQ(jp.fracture_id, 7);
    EXPECT_GE(jp.bond, 0);
    EXPECT_DOUBLE_EQ(jp.normal.x, 0.0);
    EXPECT_DOUBLE_EQ(jp.normal.y, 1.0);
    EXPECT_DOUBLE_EQ(jp.normal_distance0, 1.0);
    EXPECT_DOUBLE_EQ(jp.tangential_distance0, 0.0);
    EXPECT_DOUBLE_EQ(jp.distance0, 1.0);
    EXPECT_DOUBLE_EQ(jp.point.y, 4.5);
  }
}

TEST(Coupling, FullWidthCrackCutsEveryColumn) {
  Model m = square_lattice();
  const CouplingReport r = couple_fractures(m, one_segment(-3, 2.5, 12, 2.5));
  EXPECT_EQ(r.removed_links, 10u);
  EXPECT_EQ(r.joint_particles.size(), 20u);
}

TEST(Coupling, CrackThroughCentresRemovesEveryLinkItTouches) {
  // y = 4 exactly through the centres of row 4, x in [2.5, 6.5]: the closed links touching it
  // are the vertical bonds of columns 3..6 on both sides (8) and the horizontal bonds
  // 2-3, 3-4, 4-5, 5-6 and 6-7 that overlap it (5).
  Model m = square_lattice();
  const CouplingReport r = couple_fractures(m, one_segment(2.5, 4, 6.5, 4));
  EXPECT_EQ(r.removed_links, 13u);
  EXPECT_EQ(r.fractures[0].joint_particles, 6u + 4u + 4u);  // row 4: x = 2..7; rows 3, 5: 3..6
}

TEST(Coupling, TipJustShortOfALinkDependsOnTheTolerance) {
  // The tip at x = 2.9999995 stops 5e-7 short of the vertical link at x = 3.
  const FractureSet f = one_segment(0.2, 4.5, 2.9999995, 4.5);
  Model strict = square_lattice();
  CouplingOptions exact;
  exact.crossing_tolerance = 0.0;
  EXPECT_EQ(couple_fractures(strict, f, exact).removed_links, 2u);  // columns 1, 2
  Model loose = square_lattice();
  CouplingOptions tol;
  tol.crossing_tolerance = 2e-6;                                 // x mean radius 0.5 = 1e-6 > 5e-7
  EXPECT_EQ(couple_fractures(loose, f, tol).removed_links, 3u);  // and column 3
}

TEST(Coupling, TouchingUnbondedPairsBecomeJointPairs) {
  Model m = square_lattice();
  // Break the vertical bond 44-54 (as a failed bond would be): its pair is touching, unbonded.
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.i[k] == 44 && m.bonds.j[k] == 54) m.bonds.state[k] = BondState::broken_tension;
  const CouplingReport r = couple_fractures(m, one_segment(2.2, 4.5, 7.8, 4.5));
  EXPECT_EQ(r.removed_links, 4u);
  EXPECT_EQ(r.joint_contact_pairs, 1u);
  EXPECT_EQ(r.fractures[0].joint_contacts, 1u);
  EXPECT_EQ(r.fractures[0].joint_particles, 10u);
  EXPECT_TRUE(m.is_joint_pair(44, 54));
  EXPECT_EQ(m.joints.size(), 5u);
  // Without the contact pass the broken pair is not made joint.
  Model m2 = square_lattice();
  for (std::size_t k = 0; k < m2.bonds.size(); ++k)
    if (m2.bonds.i[k] == 44 && m2.bonds.j[k] == 54) m2.bonds.state[k] = BondState::broken_tension;
  CouplingOptions no_contacts;
  no_contacts.include_contacts = false;
  couple_fractures(m2, one_segment(2.2, 4.5, 7.8, 4.5), no_contacts);
  EXPECT_FALSE(m2.is_joint_pair(44, 54));
}

TEST(Coupling, LinkCrossingTwoFracturesIsRemovedOnceAndReportedForBoth) {
  Model m = square_lattice();
  // The first crosses bonds 42-52 and 43-53, the second (oblique) crosses 43-53 only.
  const FractureSet f = explicit_segments({{1.8, 4.5, 3.5, 4.5}, {2.7, 4.3, 3.3, 4.7}});
  const CouplingReport r = couple_fractures(m, f);
  EXPECT_EQ(r.removed_links, 2u);  // 42-52 and 43-53
  EXPECT_EQ(r.fractures[0].removed_links, 2u);
  EXPECT_EQ(r.fractures[1].removed_links, 1u);
  EXPECT_EQ(r.joint_pairs.size(), 3u);
  EXPECT_EQ(m.joints.size(), 2u);
}

TEST(Coupling, SecondInsertionKeepsJointPairsSortedAndUnique) {
  Model m = square_lattice();
  couple_fractures(m, one_segment(2.2, 4.5, 7.8, 4.5));
  const CouplingReport r = couple_fractures(m, one_segment(0.2, 4.5, 3.5, 4.5));
  // Columns 1..3 cross; column 3 was already removed, so 2 new bonds; its pair is found again
  // as a touching unbonded pair.
  EXPECT_EQ(r.removed_links, 2u);
  EXPECT_EQ(r.joint_contact_pairs, 1u);
  EXPECT_EQ(r.joint_pair_keys_added, 2u);
  EXPECT_EQ(m.joints.size(), 7u);
  EXPECT_TRUE(std::is_sorted(m.joints.keys().begin(), m.joints.keys().end()));
  EXPECT_EQ(std::adjacent_find(m.joints.keys().begin(), m.joints.keys().end()),
            m.joints.keys().end());
}

TEST(Coupling, ResultIsTheSameForAnyThreadCount) {
  // Big enough (about 76,000 bonds, 6,000 crossed) for both passes to run in parallel.
  const auto disks = test::hex_disks(160, 160, 1.0, std::sqrt(3.0) / 2.0, 0.5);
  FractureSet f;
  Rng rng(3);
  for (int k = 0; k < 300; ++k)
    f.fractures.push_back(make_segment_fracture({rng.uniform(0, 160), rng.uniform(0, 138)},
                                                rng.uniform(2, 15), rng.uniform(0, 180), k));
  std::vector<std::uint64_t> keys[2];
  std::vector<JointPair> pairs[2];
  Column<BondState> states[2];
  const int saved = omp_get_max_threads();
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t == 0 ? 1 : 3);
    Model m = test::make_model(disks, 1e-6);
    ASSERT_GT(m.bonds.size(), 65536u);
    const CouplingReport r = couple_fractures(m, f);
    keys[t] = m.joints.key_vector();
    pairs[t] = r.joint_pairs;
    states[t] = m.bonds.state;
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(keys[0], keys[1]);
  EXPECT_EQ(states[0], states[1]);
  ASSERT_EQ(pairs[0].size(), pairs[1].size());
  EXPECT_GT(pairs[0].size(), 4096u);
  for (std::size_t k = 0; k < pairs[0].size(); ++k) {
    EXPECT_EQ(pairs[0][k].bond, pairs[1][k].bond);
    EXPECT_EQ(pairs[0][k].fracture, pairs[1][k].fracture);
    EXPECT_EQ(pairs[0][k].point.x, pairs[1][k].point.x);
    EXPECT_EQ(pairs[0][k].normal_distance0, pairs[1][k].normal_distance0);
  }
}

TEST(CouplingAperture, OpeningAndSlipFollowTheDisplacementAcrossThePlane) {
  Model m = square_lattice();
  const CouplingReport r = couple_fractures(m, one_segment(2.2, 4.5, 7.8, 4.5));
  ApertureReport a0 = measure_apertures(m, r);
  ASSERT_EQ(a0.fractures.size(), 1u);
  EXPECT_EQ(a0.fractures[0].pairs, 5u);
  EXPECT_DOUBLE_EQ(a0.fractures[0].mean_opening, 0.0);
  // Lift the upper half by 0.01 and shift it by 0.002 along x, then lift column 7 by 0.03 more.
  for (std::size_t p = 0; p < m.particles.size(); ++p)
    if (m.particles.y[p] > 4.5) {
      m.particles.y[p] += 0.01;
      m.particles.x[p] += 0.002;
      if (p % 10 == 7) m.particles.y[p] += 0.03;
    }
  const ApertureReport a = measure_apertures(m, r);
  EXPECT_NEAR(a.fractures[0].mean_opening, 0.01 + 0.03 / 5.0, 1e-12);
  EXPECT_NEAR(a.fractures[0].max_opening, 0.04, 1e-12);
  EXPECT_NEAR(a.fractures[0].min_opening, 0.01, 1e-12);
  EXPECT_NEAR(a.fractures[0].mean_slip, 0.002, 1e-12);
  EXPECT_NEAR(a.max_opening, 0.04, 1e-12);
}

TEST(Coupling, RejectsBadOptions) {
  Model m = square_lattice();
  CouplingOptions o;
  o.touch_tolerance = -1;
  EXPECT_THROW(couple_fractures(m, one_segment(0, 0, 1, 1), o), Error);
  FractureSet bad;
  bad.fractures.push_back(Fracture{});
  EXPECT_THROW(couple_fractures(m, bad), Error);
}

}  // namespace
}  // namespace demdfn
