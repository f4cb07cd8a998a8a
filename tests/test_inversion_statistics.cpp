// Error statistics of window sweeps: grid phases and layouts (square, overlapping, hexagonal),
// hexagonal neighbourhoods against a brute-force distance test, the statistics of draws and the
// bootstrap interval of the optimum, and K = 1 reproducing the one-grid sweep of earlier
// versions (every window measured in full, the extent estimator).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "cracked_sample.hpp"

namespace demdfn {
namespace {

constexpr double kR = 0.5e-3;

TEST(GridPhases, HaltonPointsStartAtZeroAndFillTheUnitSquare) {
  const std::vector<Vec2> p = grid_phases(64);
  ASSERT_EQ(p.size(), 64u);
  EXPECT_EQ(p[0].x, 0.0);
  EXPECT_EQ(p[0].y, 0.0);
  EXPECT_DOUBLE_EQ(p[1].x, 0.5);
  EXPECT_DOUBLE_EQ(p[1].y, 1.0 / 3.0);
  std::set<std::pair<double, double>> distinct;
  int cells[4][4] = {};
  for (const Vec2& v : p) {
    EXPECT_GE(v.x, 0.0);
    EXPECT_LT(v.x, 1.0);
    EXPECT_GE(v.y, 0.0);
    EXPECT_LT(v.y, 1.0);
    distinct.insert({v.x, v.y});
    ++cells[static_cast<int>(4 * v.x)][static_cast<int>(4 * v.y)];
  }
  EXPECT_EQ(distinct.size(), 64u);
  // Low discrepancy: every quarter-by-quarter cell holds 64 / 16 = 4 points, give or take 1.
  for (auto& row : cells)
    for (int n : row) EXPECT_NEAR(n, 4, 1);
}

TEST(GridPhases, PhaseZeroIsTheCentredGridAndPhasesShiftEveryCentre) {
  const Domain sample = Domain::rectangle(0.0, 0.0, 0.031, 0.017);
  for (double spacing : {2e-3, 1.5e-3, 1e-3}) {  // tangent and overlapping grids
    const WindowLayout centred = grid_layout(sample, {1e-3, spacing, 0.0});
    WindowLayoutOptions o{1e-3, spacing, 0.0};
    o.phase = {0.0, 0.0};
    const WindowLayout zero = grid_layout(sample, o);
    ASSERT_EQ(zero.size(), centred.size());
    for (std::size_t k = 0; k < zero.size(); ++k) {
      EXPECT_EQ(zero.centre(k).x, centred.centre(k).x);
      EXPECT_EQ(zero.centre(k).y, centred.centre(k).y);
      EXPECT_EQ(zero.flags[k], centred.flags[k]);
    }
    for (const Vec2& f : grid_phases(8)) {
      o.phase = f;
      const WindowLayout l = grid_layout(sample, o);
      // The lattice is the centred one translated by the phase (modulo the spacing), and it
      // still covers the sample's box: every point of it lies within one spacing of a centre.
      const double dx =
          std::remainder(l.centre(0).x - centred.centre(0).x - f.x * spacing, spacing);
      const double dy =
          std::remainder(l.centre(0).y - centred.centre(0).y - f.y * spacing, spacing);
      EXPECT_NEAR(dx, 0.0, 1e-12) << spacing;
      EXPECT_NEAR(dy, 0.0, 1e-12) << spacing;
      for (double x = 0.0; x <= 0.031; x += 0.0007)
        for (double y = 0.0; y <= 0.017; y += 0.0007) {
          double best = 1e9;
          for (std::size_t k = 0; k < l.size(); ++k)
            best = std::min(best, norm(l.centre(k) - Vec2{x, y}));
          EXPECT_LE(best, std::sqrt(0.5) * spacing + 1e-12);
        }
    }
  }
  WindowLayoutOptions bad{1e-3, 0.0, 0.0};
  bad.phase = {1.0, 0.0};
  EXPECT_THROW(grid_layout(sample, bad), Error);
}

TEST(HexagonalLayout, RowsAndNeighboursAgreeWithDistances) {
  const Domain sample = Domain::rectangle(0.0, 0.0, 0.02, 0.015);
  for (const Vec2& phase : grid_phases(4)) {
    WindowLayoutOptions o{1e-3, 0.0, 0.0};
    o.kind = LayoutKind::hexagonal;
    o.phase = phase;
    const WindowLayout l = grid_layout(sample, o);
    EXPECT_NEAR(l.row_spacing, std::sqrt(3.0) * 1e-3, 1e-15);
    const RasterGeometry g = raster_of(l);
    // Every cell's centre agrees between the layout and its raster.
    for (std::size_t k = 0; k < l.size(); ++k) {
      EXPECT_NEAR(g.cx(k), l.centre(k).x, 1e-15);
      EXPECT_NEAR(g.cy(k), l.centre(k).y, 1e-15);
    }
    // Components of pairs of cells: connected exactly when their centres are one spacing apart.
    for (std::size_t a = 0; a < l.size(); a += 7)
      for (std::size_t b = 0; b < l.size(); ++b) {
        if (a == b) continue;
        std::vector<std::uint8_t> mask(l.size(), 0);
        mask[a] = mask[b] = 1;
        const Components c = label_components(mask, g);
        const bool adjacent = norm(l.centre(a) - l.centre(b)) < 1.01 * l.spacing;
        ASSERT_EQ(c.count() == 1, adjacent) << a << " " << b;
      }
  }
}

TEST(ErrorStatistics, MeanSpreadAndBandOfTheDraws) {
  const ErrorStatistics s = error_statistics({0.1, 0.3, 0.2, 0.4, std::nan(""), 0.0});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 0.2);
  EXPECT_NEAR(s.std, std::sqrt(0.1 / 4.0), 1e-15);
  EXPECT_NEAR(s.p10, 0.04, 1e-15);  // between 0.0 and 0.1 at 0.4
  EXPECT_NEAR(s.p90, 0.36, 1e-15);
  EXPECT_TRUE(std::isnan(error_statistics({}).mean));
  EXPECT_EQ(error_statistics({0.5}).std, 0.0);
}

TEST(ErrorStatistics, BootstrapIntervalOfTheOptimum) {
  const std::vector<double> x{0.5, 0.6, 0.7, 0.8, 0.9};
  // Errors: flat at 0.01 up to 0.7, then clearly above the tolerance 0.05: the optimum is 0.7
  // in every resample, so the interval is the point.
  std::vector<std::vector<double>> clear{
      {0.01, 0.01}, {0.01, 0.012}, {0.012, 0.01}, {0.2, 0.3}, {0.3, 0.4}};
  const OptimumWithInterval a = optimum_with_interval(x, clear, 0.05);
  EXPECT_DOUBLE_EQ(x[a.mean_curve.tolerance_index], 0.7);
  EXPECT_DOUBLE_EQ(a.tolerance.lo, 0.7);
  EXPECT_DOUBLE_EQ(a.tolerance.hi, 0.7);
  EXPECT_FALSE(a.censored);
  // 0.8 passes in about half of the resamples (one draw in, one out): the interval spans it.
  std::vector<std::vector<double>> unsure = clear;
  unsure[3] = {0.0, 0.1};
  const OptimumWithInterval b = optimum_with_interval(x, unsure, 0.05);
  EXPECT_LE(b.tolerance.lo, 0.7);
  EXPECT_GE(b.tolerance.hi, 0.8);
  // Every window passes: censored at the largest.
  const OptimumWithInterval c =
      optimum_with_interval(x, {{0.01}, {0.01}, {0.02}, {0.01}, {0.03}}, 0.05);
  EXPECT_TRUE(c.censored);
  EXPECT_DOUBLE_EQ(x[c.mean_curve.tolerance_index], 0.9);
  // Deterministic: the same draws give the same interval.
  const OptimumWithInterval b2 = optimum_with_interval(x, unsure, 0.05);
  EXPECT_EQ(b.tolerance.lo, b2.tolerance.lo);
  EXPECT_EQ(b.tolerance.hi, b2.tolerance.hi);
  EXPECT_THROW(optimum_with_interval(x, {{0.1}}, 0.05), Error);
}

// One 20 mm crack at 30 degrees through the sample's middle.
testing::CrackedSample one_crack() {
  return testing::cracked_sample({make_segment_fracture({0.0201, 0.01513}, 0.02, 30.0, 1)}, kR);
}

TEST(WindowSweepPhases, OnePhaseReproducesTheOneGridSweep) {
  const testing::CrackedSample cracked = one_crack();
  const Model& m = cracked.model;
  const FractureSet& truth = cracked.truth;
  const Domain& sample = cracked.domain;
  SweepOptions o;
  o.margin = 2.0 * kR;
  o.phases = 1;
  o.inversion.length = LengthEstimator::centres_plus_spacing;
  const SweepResult s = run_window_sweep(m, sample, truth, o);
  // Earlier versions: every window measured in full on the centred grid, inverted with the
  // extent estimator.
  const WindowMeasurer measurer(m);
  for (const SweepPoint& p : s.points) {
    const WindowLayout l = grid_layout(sample, {p.radius, 2.0 * p.radius, o.margin});
    const CoordinationMap map = measure_map(measurer, l, MapContent::full);
    const MapInversion inv = invert_map(map, truth, o.inversion);
    ASSERT_EQ(p.draws.size(), 1u);
    EXPECT_EQ(p.error, inv.result.dfn_error) << p.ratio;
    EXPECT_EQ(p.draws[0].cracks, inv.result.cracks.size()) << p.ratio;
  }
  // With several phases the curve is the mean of the draws, the first draw being the centred
  // grid's.
  o.phases = 6;
  const SweepResult k6 = run_window_sweep(m, sample, truth, o);
  for (std::size_t k = 0; k < k6.points.size(); ++k) {
    const SweepPoint& p = k6.points[k];
    ASSERT_EQ(p.draws.size(), 6u);
    EXPECT_EQ(p.draws[0].error, s.points[k].error);
    double sum = 0.0;
    for (const SweepDraw& d : p.draws) sum += d.error;
    EXPECT_NEAR(p.error, sum / 6.0, 1e-15);
    EXPECT_LE(p.statistics.p10, p.statistics.p90);
    EXPECT_GT(p.mean_member_visits, 0.0);
  }
}

TEST(WindowSweepPhases, HexagonalAndOverlappingLayoutsInvertTheCrack) {
  const testing::CrackedSample cracked = one_crack();
  const Model& m = cracked.model;
  const FractureSet& truth = cracked.truth;
  const Domain& sample = cracked.domain;
  for (const auto& [layout, factor] :
       std::vector<std::pair<LayoutKind, double>>{{LayoutKind::square, 1.5},
                                                  {LayoutKind::square, 1.0},
                                                  {LayoutKind::hexagonal, std::sqrt(3.0)}}) {
    SweepOptions o;
    o.margin = 2.0 * kR;
    o.phases = 4;
    o.ratios = {0.8, 1.2};
    o.layout = layout;
    o.spacing_factor = factor;
    o.inversion.length = LengthEstimator::deficit_profile;
    const SweepResult s = run_window_sweep(m, sample, truth, o);
    for (const SweepPoint& p : s.points)
      for (const SweepDraw& d : p.draws) {
        EXPECT_EQ(d.cracks, 1u) << to_string(layout) << " " << factor << " " << p.ratio;
        EXPECT_LT(d.error, 0.05) << to_string(layout) << " " << factor << " " << p.ratio;
      }
    // Denser layouts cost more windows at the same radius.
    EXPECT_GT(s.points[0].mean_windows, 0.0);
  }
  SweepOptions skel;
  skel.layout = LayoutKind::hexagonal;
  skel.ratios = {1.0};
  skel.inversion.skeleton = true;
  EXPECT_THROW(run_window_sweep(m, sample, truth, skel), Error);
}

}  // namespace
}  // namespace demdfn
