// Global coordination numbers and single measurement windows on hand-built configurations:
// member counts (centres exactly on the circle are members), both forms with the undefined
// case, porosity against a sampled-area oracle, and the average stress with its half
// weighting of pairs that straddle the circle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "measure/coordination.hpp"
#include "measure/window.hpp"
#include "measure/window_layout.hpp"
#include "solver/model.hpp"

namespace demdfn {
namespace {

// Five disks of radius 1 on the x axis at x = 0, 2, 4, 6, 8, bonded in a chain:
// counts 1, 2, 2, 2, 1.
Model chain() {
  Model m;
  for (int k = 0; k < 5; ++k) m.particles.add(2.0 * k, 0.0, 1.0, 1.0, 1.0);
  for (int k = 0; k < 4; ++k) m.bonds.add(k, k + 1, 2.0, 1, 1, 1, 1, 1, 1, 1, 1);
  m.bonds.build_incidence(5);
  m.skin = 0.1;
  m.rebuild_contacts();
  return m;
}

// Sampled area of disk (0, 0, r) inside circle (d, 0, R): midpoint rule on a fine grid.
double sampled_area(double r, double big_r, double d) {
  const int n = 1500;
  const double h = 2.0 * r / n;
  double area = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double x = -r + (a + 0.5) * h, y = -r + (b + 0.5) * h;
      if (x * x + y * y <= r * r && (x - d) * (x - d) + y * y <= big_r * big_r) area += h * h;
    }
  return area;
}

TEST(CoordinationGlobal, ItascaAndThorntonForms) {
  const CoordinationTally t = tally_counts({1, 2, 2, 2, 1});
  EXPECT_EQ(t.particles, 5u);
  EXPECT_EQ(t.contact_sum, 8);
  EXPECT_EQ(t.one_contact, 2u);
  EXPECT_DOUBLE_EQ(*t.itasca(), 8.0 / 5.0);
  EXPECT_DOUBLE_EQ(*t.thornton(), (8.0 - 2.0) / (5.0 - 2.0));
  // With suspended particles: N0 = 2 are left out by Thornton only.
  const CoordinationTally s = tally_counts({0, 0, 3, 3, 1});
  EXPECT_DOUBLE_EQ(*s.itasca(), 7.0 / 5.0);
  EXPECT_DOUBLE_EQ(*s.thornton(), (7.0 - 1.0) / (5.0 - 1.0 - 2.0));
}

TEST(CoordinationGlobal, UndefinedFormsAreReportedNotDivided) {
  EXPECT_FALSE(tally_counts({}).itasca().has_value());
  EXPECT_FALSE(tally_counts({}).thornton().has_value());
  const CoordinationTally t = tally_counts({1, 1, 0});  // a lone bonded pair and a loose disk
  EXPECT_DOUBLE_EQ(*t.itasca(), 2.0 / 3.0);
  EXPECT_FALSE(t.thornton().has_value());
}

TEST(CoordinationGlobal, ModelChain) {
  const Model m = chain();
  const CoordinationTally t = global_coordination(m);
  EXPECT_DOUBLE_EQ(*t.itasca(), 1.6);
  EXPECT_DOUBLE_EQ(*t.thornton(), 2.0);
}

TEST(CoordinationWindow, CentresOnTheCircleAreMembers) {
  const Model m = chain();
  const WindowMeasurer w(m);
  // Centre (4, 0), R = 2: the disks at 2 and 6 lie exactly on the circle.
  const WindowMeasurement a = w.measure({{4.0, 0.0}, 2.0});
  EXPECT_EQ(a.members(), 3u);
  EXPECT_EQ(w.members({{4.0, 0.0}, 2.0}), (std::vector<std::uint32_t>{1, 2, 3}));
  ASSERT_TRUE(a.defined);
  EXPECT_DOUBLE_EQ(a.value, 2.0);  // members' contacts with outside disks count
  // Just below, the two on the circle drop out.
  const WindowMeasurement b = w.measure({{4.0, 0.0}, 2.0 - 1e-9});
  EXPECT_EQ(b.members(), 1u);
  EXPECT_DOUBLE_EQ(b.value, 2.0);
  // Centre (1, 0), R = 1: members at 0 and 2 (both on the circle), counts 1 + 2.
  const WindowMeasurement c = w.measure({{1.0, 0.0}, 1.0});
  EXPECT_EQ(c.members(), 2u);
  EXPECT_DOUBLE_EQ(c.value, 1.5);
  WindowOptions thornton;
  thornton.form = CoordinationForm::thornton;
  const WindowMeasurer wt(m, thornton);
  EXPECT_DOUBLE_EQ(wt.measure({{1.0, 0.0}, 1.0}).value, (3.0 - 1.0) / (2.0 - 1.0));
  // Only disk 0 (one contact): Thornton undefined; Itasca 1.
  const WindowMeasurement d = wt.measure({{-0.5, 0.0}, 0.6});
  EXPECT_EQ(d.members(), 1u);
  EXPECT_FALSE(d.defined);
  EXPECT_TRUE(std::isnan(d.value));
  EXPECT_DOUBLE_EQ(w.measure({{-0.5, 0.0}, 0.6}).value, 1.0);
}

TEST(CoordinationWindow, EmptyWindowIsUndefined) {
  const Model m = chain();
  const WindowMeasurement e = WindowMeasurer(m).measure({{4.0, 10.0}, 1.0});
  EXPECT_EQ(e.members(), 0u);
  EXPECT_FALSE(e.defined);
  EXPECT_DOUBLE_EQ(e.porosity, 1.0);
  EXPECT_THROW(WindowMeasurer(m).measure({{0.0, 0.0}, 0.0}), Error);
}

TEST(CoordinationWindow, CountRuleDecidesWhatCounts) {
  Model m = chain();
  // A loose disk touching disk 2 from above (overlap 0.1), no bond.
  m.particles.add(4.0, 1.9, 1.0, 1.0, 1.0);
  m.bonds.build_incidence(6);
  m.rebuild_contacts();
  const WindowMeasurement paper = WindowMeasurer(m).measure({{4.0, 0.0}, 2.0});
  EXPECT_EQ(paper.members(), 4u);  // disk 5 at distance 1.9
  EXPECT_DOUBLE_EQ(paper.value, (2.0 + 3.0 + 2.0 + 1.0) / 4.0);
  WindowOptions bonds;
  bonds.rule = CountRule::bonds_only();
  EXPECT_DOUBLE_EQ(WindowMeasurer(m, bonds).measure({{4.0, 0.0}, 2.0}).value, 6.0 / 4.0);
}

TEST(CoordinationWindow, LensAreaClosedForms) {
  const double pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(disk_circle_intersection_area(1.0, 3.0, 1.5), pi);   // disk inside
  EXPECT_DOUBLE_EQ(disk_circle_intersection_area(3.0, 1.0, 0.5), pi);   // circle inside
  EXPECT_DOUBLE_EQ(disk_circle_intersection_area(1.0, 2.0, 3.0), 0.0);  // tangent outside
  EXPECT_DOUBLE_EQ(disk_circle_intersection_area(1.0, 2.0, 1.0), pi);   // tangent inside
  // Two unit circles at distance 1: 2 pi / 3 - sqrt(3) / 2.
  EXPECT_NEAR(disk_circle_intersection_area(1.0, 1.0, 1.0), 2.0 * pi / 3.0 - std::sqrt(3.0) / 2.0,
              1e-14);
  for (double d : {0.3, 1.0, 1.7, 2.5})
    EXPECT_NEAR(disk_circle_intersection_area(1.0, 2.0, d), sampled_area(1.0, 2.0, d), 2e-3) << d;
}

TEST(CoordinationWindow, PorosityFromExactAreas) {
  const Model m = chain();
  const WindowMeasurement a = WindowMeasurer(m).measure({{4.0, 0.0}, 2.0});
  // Disk 2 whole, disks 1 and 3 halves of lenses at d = 2, disks 0 and 4 outside (d = 4).
  const double lens = disk_circle_intersection_area(1.0, 2.0, 2.0);
  EXPECT_NEAR(lens, sampled_area(1.0, 2.0, 2.0), 2e-3);
  EXPECT_NEAR(a.solid_area, std::numbers::pi + 2.0 * lens, 1e-12);
  EXPECT_NEAR(a.porosity, 1.0 - (std::numbers::pi + 2.0 * lens) / (4.0 * std::numbers::pi), 1e-12);
}

TEST(CoordinationWindow, StressWeightsStraddlingPairsByHalf) {
  Model m = chain();
  // Force on i along +x (tension) of 1, 2, 3, 4 N in the four bonds.
  for (int k = 0; k < 4; ++k) m.bonds.force[k] = PairForce{k + 1.0, 0.0, 0.0, 0.0};
  const WindowMeasurement a = WindowMeasurer(m).measure({{4.0, 0.0}, 2.0});
  // Members 1, 2, 3: bonds (1,2) and (2,3) whole, (0,1) and (3,4) half; branch 2 along x.
  const double expected = (0.5 * 1.0 + 2.0 + 3.0 + 0.5 * 4.0) * 2.0 / (4.0 * std::numbers::pi);
  EXPECT_NEAR(a.stress[0], expected, 1e-12);
  EXPECT_DOUBLE_EQ(a.stress[1], 0.0);
  EXPECT_DOUBLE_EQ(a.stress[2], 0.0);
  EXPECT_DOUBLE_EQ(a.stress[3], 0.0);
}

TEST(CoordinationLayout, RectangleGridOfTangentCircles) {
  const Domain sample = Domain::rectangle(0, 0, 10, 6);
  const WindowLayout l = grid_layout(sample, {1.0, 0.0, 0.0});
  EXPECT_EQ(l.nx, 5);
  EXPECT_EQ(l.ny, 3);
  EXPECT_DOUBLE_EQ(l.spacing, 2.0);
  EXPECT_DOUBLE_EQ(l.centre(0).x, 1.0);
  EXPECT_DOUBLE_EQ(l.centre(0).y, 1.0);
  EXPECT_DOUBLE_EQ(l.centre(14).x, 9.0);
  for (std::uint8_t f : l.flags) EXPECT_EQ(f, 0);  // tangent to the edge is inside
  // A margin cuts the windows tangent to the edge, i.e. all but the middle row's inner three.
  const WindowLayout m = grid_layout(sample, {1.0, 0.0, 0.1});
  for (std::size_t k = 0; k < m.size(); ++k) {
    const bool inner = k / 5 == 1 && k % 5 >= 1 && k % 5 <= 3;
    EXPECT_EQ(m.flags[k], inner ? 0 : kWindowCut) << k;
  }
  // Spacing 3 over 10 x 6: 4 x 2 windows centred on the box; the outer ones stick out.
  const WindowLayout s = grid_layout(sample, {1.0, 3.0, 0.0});
  EXPECT_EQ(s.nx, 4);
  EXPECT_EQ(s.ny, 2);
  EXPECT_DOUBLE_EQ(s.centre(0).x, 0.5);
  EXPECT_EQ(s.flags[0], kWindowCut);
  EXPECT_EQ(s.flags[1], 0);
  EXPECT_THROW(grid_layout(sample, {0.0, 0.0, 0.0}), Error);
  EXPECT_DOUBLE_EQ(window_radius_from_ratio(0.8, 0.5e-3), 0.8e-3);
}

TEST(CoordinationLayout, DiscSampleCutsCornerWindows) {
  const WindowLayout l = grid_layout(Domain::circle({0, 0}, 10), {2.0, 0.0, 0.0});
  ASSERT_EQ(l.nx, 5);
  EXPECT_DOUBLE_EQ(l.centre(0).x, -8.0);
  EXPECT_EQ(l.flags[2 * 5 + 2], 0);           // centre
  EXPECT_EQ(l.flags[2 * 5 + 4], 0);           // (8, 0): tangent inside
  EXPECT_EQ(l.flags[4 * 5 + 4], kWindowCut);  // (8, 8)
}

}  // namespace
}  // namespace demdfn
