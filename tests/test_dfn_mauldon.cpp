// Mauldon circular-window estimators: hand-checked counts, refusal of circles outside the
// mapped area, and unbiasedness on Poisson (Baecher) networks.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dfn/baecher.hpp"
#include "dfn/mauldon.hpp"
#include "dfn/placements.hpp"

namespace demdfn {
namespace {

TEST(DfnMauldon, CountsEndsAndIntersectionsPerTrace) {
  FractureSet s = explicit_segments({{-5, 0, 5, 0},     // through: m = 2, n = 0
                                     {0, 1, 0, 4},      // one end inside: m = 1, n = 1
                                     {0.5, 0.5, 1, 1},  // inside: m = 0, n = 2
                                     {5, 5, 6, 6}});    // outside: nothing
  // A polyline wandering inside: its interior vertices are not ends.
  Fracture z;
  z.id = 9;
  z.points = {Vec2{-1, -1}, Vec2{-0.5, -1.2}, Vec2{0.2, -1.5}, Vec2{1.0, -1.0}};
  s.fractures.push_back(z);  // all inside the circle of radius 2: n = 2, m = 0
  const Domain area = Domain::rectangle(-10, -10, 10, 10);
  const MauldonEstimate e = mauldon_estimate(s, {{0, 0}, 2.0}, area);
  EXPECT_EQ(e.intersections, 3u);
  EXPECT_EQ(e.ends_inside, 5u);
  EXPECT_DOUBLE_EQ(e.p21, 3.0 / 8.0);
  EXPECT_DOUBLE_EQ(e.p20, 5.0 / (2.0 * std::numbers::pi * 4.0));
  EXPECT_DOUBLE_EQ(e.mean_length, std::numbers::pi * 2.0 / 2.0 * 3.0 / 5.0);
  EXPECT_TRUE(e.mean_length_defined);
}

TEST(DfnMauldon, NoEndsInsideLeavesMeanLengthUndefined) {
  const FractureSet s = explicit_segments({{-5, 0, 5, 0}});
  const MauldonEstimate e = mauldon_estimate(s, {{0, 0}, 1.0}, Domain::rectangle(-5, -5, 5, 5));
  EXPECT_FALSE(e.mean_length_defined);
  EXPECT_TRUE(std::isnan(e.mean_length));
  EXPECT_DOUBLE_EQ(e.p21, 0.5);
}

TEST(DfnMauldon, RefusesCirclesOutsideTheMappedArea) {
  const FractureSet s = explicit_segments({{0, 0, 1, 1}});
  try {
    mauldon_estimate(s, {{0.5, 0.5}, 0.6}, Domain::rectangle(0, 0, 1, 1));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not inside the mapped area"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(mauldon_estimate(s, {{0.5, 0.5}, 0.0}, Domain::rectangle(0, 0, 1, 1)), Error);
  EXPECT_THROW(mauldon_estimate(s, {{0.0, 0.0}, 0.5}, Domain::circle({0, 0}, 0.49)), Error);
  EXPECT_NO_THROW(mauldon_estimate(s, {{0.0, 0.0}, 0.5}, Domain::circle({0, 0}, 0.5)));
}

TEST(DfnMauldon, EstimatorsAreUnbiasedOnPoissonNetworks) {
  // Poisson centres with intensity 4 (margin: stationary up to the boundary), lengths uniform
  // on [0.5, 1.5] (mean 1), isotropic: P21 = 4, P20 = 4, mean length = 1. Windows of radius
  // 1.5 on a grid inside the domain; 30 seeds x 36 windows.
  const double lambda = 4.0;
  BaecherParams p;
  p.stop = BaecherParams::Stop::poisson;
  p.intensity = lambda;
  p.length = LengthDistribution::uniform(0.5, 1.5);
  p.margin = 0.75;
  const Domain d = Domain::rectangle(0, 0, 20, 20);
  std::vector<MauldonCircle> windows;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) windows.push_back({{2.0 + 3.2 * i, 2.0 + 3.2 * j}, 1.5});
  double sum_p21 = 0, sum_true = 0, sum_p20 = 0, m_total = 0, n_total = 0;
  int count = 0;
  const int seeds = 30;
  for (int s = 1; s <= seeds; ++s) {
    p.seed = static_cast<std::uint64_t>(s);
    BaecherReport rep;
    const FractureSet set = generate_baecher(p, d, &rep);
    sum_true += rep.p21;
    for (const auto& e : mauldon_estimates(set, windows, d)) {
      sum_p21 += e.p21;
      sum_p20 += e.p20;
      m_total += static_cast<double>(e.intersections);
      n_total += static_cast<double>(e.ends_inside);
      ++count;
    }
  }
  const double exact_p21 = sum_true / seeds;  // of the same realisations
  EXPECT_NEAR(exact_p21, lambda, 0.03 * lambda);
  EXPECT_NEAR(sum_p21 / count, exact_p21, 0.03 * exact_p21);
  EXPECT_NEAR(sum_p21 / count, lambda, 0.03 * lambda);
  EXPECT_NEAR(sum_p20 / count, lambda, 0.05 * lambda);
  // Pooled mean trace length (ratio of sums, the usual way to combine windows).
  EXPECT_NEAR(std::numbers::pi * 1.5 / 2.0 * m_total / n_total, 1.0, 0.05);
}

}  // namespace
}  // namespace demdfn
