// Crack inversion on synthetic rasters (known segments: length and angle within one pixel),
// binarisation thresholds, component labelling, matching with merged / missed / false
// positive reports, and the optimal-window criteria on synthetic error curves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "inversion/binarise.hpp"
#include "inversion/crack_extraction.hpp"
#include "inversion/crack_matching.hpp"
#include "inversion/optimal_window.hpp"
#include "inversion/skeleton.hpp"
#include "raster/components.hpp"

namespace demdfn {
namespace {

// Marks every cell that the segment passes through (dense sampling of the segment).
void draw(std::vector<std::uint8_t>& mask, const RasterGeometry& g, Vec2 a, Vec2 b) {
  const int n = 20000;
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = a + (static_cast<double>(k) / n) * (b - a);
    const int i = static_cast<int>(std::floor((p.x - g.x0) / g.spacing + 0.5));
    const int j = static_cast<int>(std::floor((p.y - g.y0) / g.spacing + 0.5));
    if (i >= 0 && i < g.nx && j >= 0 && j < g.ny) mask[static_cast<std::size_t>(j) * g.nx + i] = 1;
  }
}

double axial_difference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

TEST(InversionRaster, RecoversLengthAndAngleWithinOnePixel) {
  const RasterGeometry g{80, 80, 0.0, 0.0, 1.0};
  for (double dip : {0.0, 17.0, 30.0, 45.0, 60.0, 90.0, 123.0, 160.0}) {
    for (double length : {12.0, 25.0, 50.0}) {
      const double t = dip * std::numbers::pi / 180.0;
      const Vec2 c{40.3, 39.8}, u{std::cos(t), std::sin(t)};
      const Vec2 a = c - 0.5 * length * u, b = c + 0.5 * length * u;
      std::vector<std::uint8_t> mask(g.size(), 0);
      draw(mask, g, a, b);
      // Thin raster: the centre extent is the unbiased estimator.
      const auto cracks = extract_cracks(mask, g, 1, LengthEstimator::centres);
      ASSERT_EQ(cracks.size(), 1u) << dip << " " << length;
      EXPECT_LE(std::abs(cracks[0].length - length), 1.0) << dip << " " << length;
      // One pixel at the crack's end: the angle error moves an end by less than a pixel.
      EXPECT_LE(
          axial_difference(cracks[0].angle_deg, dip) * std::numbers::pi / 180.0 * 0.5 * length, 1.0)
          << dip << " " << length;
      EXPECT_LE(std::hypot(cracks[0].centroid.x - c.x, cracks[0].centroid.y - c.y), 1.0);
    }
  }
}

TEST(InversionRaster, CentreExtentPlusOneSpacing) {
  const RasterGeometry g{20, 20, 0.0, 0.0, 2.0};
  std::vector<std::uint8_t> run(g.size(), 0), diag(g.size(), 0);
  for (int i = 3; i < 13; ++i) run[5 * 20 + i] = 1;
  for (int i = 2; i < 9; ++i) diag[i * 20 + i] = 1;
  const auto r = extract_cracks(run, g), d = extract_cracks(diag, g);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0].length, 20.0);
  EXPECT_DOUBLE_EQ(r[0].angle_deg, 0.0);
  EXPECT_DOUBLE_EQ(r[0].area, 40.0);
  EXPECT_DOUBLE_EQ(r[0].centroid.x, 15.0);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].length, 6 * 2.0 * std::sqrt(2.0) + 2.0, 1e-12);
  EXPECT_NEAR(extract_cracks(diag, g, 1, LengthEstimator::centres)[0].length,
              6 * 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d[0].angle_deg, 45.0, 1e-12);
  // A single cell: one spacing, angle 0.
  std::vector<std::uint8_t> one(g.size(), 0);
  one[42] = 1;
  EXPECT_DOUBLE_EQ(extract_cracks(one, g)[0].length, 2.0);
}

TEST(InversionComponents, EightConnectivity) {
  // Diagonal neighbours join; a one-cell gap separates.
  const std::vector<std::uint8_t> m{1, 0, 0, 1,  //
                                    0, 1, 0, 1,  //
                                    0, 0, 0, 0,  //
                                    1, 1, 0, 0};
  const Components c = label_components(m, 4, 4);
  ASSERT_EQ(c.count(), 3u);
  EXPECT_EQ(c.cells[0], (std::vector<std::size_t>{0, 5}));
  EXPECT_EQ(c.cells[1], (std::vector<std::size_t>{3, 7}));
  EXPECT_EQ(c.cells[2], (std::vector<std::size_t>{12, 13}));
  EXPECT_EQ(c.label[2], -1);
  EXPECT_THROW(label_components(m, 3, 4), Error);
}

TEST(InversionBinarise, MatrixValueMinusMarginAndOtsu) {
  const std::vector<double> v{6, 6, 6, 6, 6, 5.9, 5.5, 4.0, 3.0, 6, 0.0};
  std::vector<std::uint8_t> use(v.size(), 1);
  use.back() = 0;  // a cut window is ignored
  const Binarisation b = binarise(v, use);
  EXPECT_DOUBLE_EQ(b.matrix_value, 6.0);
  EXPECT_DOUBLE_EQ(b.threshold, 5.75);
  EXPECT_EQ(b.cracked, (std::vector<std::uint8_t>{0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0}));
  ThresholdOptions otsu;
  otsu.method = ThresholdMethod::otsu;
  const Binarisation o = binarise(v, use, otsu);
  EXPECT_DOUBLE_EQ(o.threshold, 4.75);  // between {3, 4} and {5.5, 5.9, 6}
  EXPECT_EQ(o.cracked_count, 2u);
  // A uniform map: nothing is cracked with either method.
  const std::vector<double> flat(5, 6.0);
  const std::vector<std::uint8_t> all(5, 1);
  EXPECT_EQ(binarise(flat, all).cracked_count, 0u);
  EXPECT_EQ(binarise(flat, all, otsu).cracked_count, 0u);
}

FractureSet segments(std::vector<std::array<double, 4>> s) {
  FractureSet set;
  std::int64_t id = 10;
  for (auto& e : s) set.fractures.push_back({id++, 0, {{e[0], e[1]}, {e[2], e[3]}}, {}, {}});
  return set;
}

TEST(InversionMatching, CollinearCracksMergeOnACoarseRaster) {
  // Two collinear cracks x in [10, 30] and [34, 54] at y = 20, gap 4.
  const FractureSet truth = segments({{10, 20, 30, 20}, {34, 20, 54, 20}});
  // Fine raster (spacing 1): two components, each matched, errors below one pixel per crack.
  const RasterGeometry fine{64, 40, 0.0, 0.0, 1.0};
  std::vector<std::uint8_t> mf(fine.size(), 0);
  for (const Fracture& f : truth.fractures) draw(mf, fine, f.points[0], f.points[1]);
  const InversionResult rf = match_cracks(extract_cracks(mf, fine), fine, truth);
  ASSERT_EQ(rf.cracks.size(), 2u);
  EXPECT_TRUE(rf.merged_ids.empty());
  for (const FractureMatch& m : rf.fractures) {
    EXPECT_EQ(m.status, MatchStatus::matched);
    EXPECT_LE(m.error, 1.0 / 20.0);
  }
  // Coarse raster (spacing 5): cells of half-width 2.5 close the gap: one component over both.
  const RasterGeometry coarse{13, 8, 0.0, 0.0, 5.0};
  std::vector<std::uint8_t> mc(coarse.size(), 0);
  for (const Fracture& f : truth.fractures) draw(mc, coarse, f.points[0], f.points[1]);
  const InversionResult rc = match_cracks(extract_cracks(mc, coarse), coarse, truth);
  ASSERT_EQ(rc.cracks.size(), 1u);
  EXPECT_EQ(rc.merged_ids, (std::vector<std::int64_t>{10, 11}));
  EXPECT_EQ(rc.merged_cracks, (std::vector<std::size_t>{0}));
  for (const FractureMatch& m : rc.fractures) {
    EXPECT_EQ(m.status, MatchStatus::merged);
    EXPECT_TRUE(std::isnan(m.error));
  }
  EXPECT_TRUE(std::isnan(rc.mean_crack_error));
  EXPECT_TRUE(std::isnan(rc.crack_matches[0].error));
  // The DFN error still counts the merged component once against both lengths.
  EXPECT_NEAR(rc.dfn_error, std::abs(rc.cracks[0].length - 40.0) / 40.0, 1e-12);
  const auto j = inversion_json(rc);
  EXPECT_EQ(j["merged_fracture_ids"].size(), 2u);
  EXPECT_EQ(j["fractures"][0]["status"], "merged");
  EXPECT_TRUE(j["fractures"][0]["relative_length_error"].is_null());
}

TEST(InversionMatching, MissedAndFalsePositivesAreReported) {
  const FractureSet truth = segments({{5, 5, 15, 5}, {5, 30, 15, 30}});
  const RasterGeometry g{40, 40, 0.0, 0.0, 1.0};
  std::vector<std::uint8_t> m(g.size(), 0);
  draw(m, g, {5, 5}, {15, 5});     // the first crack
  draw(m, g, {30, 20}, {35, 25});  // something that is no crack
  const InversionResult r = match_cracks(extract_cracks(m, g), g, truth);
  ASSERT_EQ(r.cracks.size(), 2u);
  EXPECT_EQ(r.missed_ids, (std::vector<std::int64_t>{11}));
  EXPECT_EQ(r.false_positives, (std::vector<std::size_t>{1}));
  EXPECT_EQ(r.fractures[0].status, MatchStatus::matched);
  EXPECT_EQ(r.fractures[1].status, MatchStatus::missed);
  EXPECT_NEAR(r.fractures[0].error, std::abs(r.cracks[0].length - 10.0) / 10.0, 1e-12);
  EXPECT_NEAR(r.dfn_error, std::abs(r.cracks[0].length - 20.0) / 20.0, 1e-12);
  const auto j = inversion_json(r);
  EXPECT_EQ(j["cracks"][0]["fracture_ids"], (std::vector<std::int64_t>{10}));
  EXPECT_TRUE(j["cracks"][0].contains("length_m"));
  EXPECT_TRUE(j["cracks"][0].contains("angle_deg"));
  EXPECT_EQ(j["false_positive_cracks"], (std::vector<std::size_t>{1}));
}

TEST(InversionMatching, SplitCrackSumsItsPieces) {
  const FractureSet truth = segments({{5, 5, 35, 5}});
  const RasterGeometry g{40, 10, 0.0, 0.0, 1.0};
  std::vector<std::uint8_t> m(g.size(), 0);
  draw(m, g, {5, 5}, {15, 5});
  draw(m, g, {20, 5}, {35, 5});
  const InversionResult r = match_cracks(extract_cracks(m, g), g, truth);
  ASSERT_EQ(r.cracks.size(), 2u);
  EXPECT_EQ(r.fractures[0].status, MatchStatus::split);
  EXPECT_DOUBLE_EQ(r.fractures[0].estimated_length, r.cracks[0].length + r.cracks[1].length);
}

const std::vector<double> kRatios{0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6};

TEST(InversionOptimalWindow, FlatThenRisingCurve) {
  const std::vector<double> e{0.05, 0.05, 0.06, 0.07, 0.08, 0.12, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  const OptimalWindow o = select_optimal_window(kRatios, e, 0.05);
  // Tolerance: the last of the leading run within 0.05 + 0.05 = 0.10 -> 0.08 at 0.9.
  EXPECT_EQ(o.tolerance_index, 4u);
  // Knee: farthest below the chord in scaled units -> 0.12 at 1.0 (by hand: 0.347 vs 0.317
  // at 0.9 and 0.315 at 1.1).
  EXPECT_EQ(o.knee_index, 5u);
  ASSERT_EQ(o.first_differences.size(), 11u);
  EXPECT_NEAR(o.first_differences[4], 0.04, 1e-15);
  EXPECT_EQ(o.index(WindowCriterion::knee), 5u);
}

TEST(InversionOptimalWindow, ToleranceMustHoldFromTheStart) {
  const std::vector<double> e{0.05, 0.2, 0.06, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3};
  EXPECT_EQ(select_optimal_window(kRatios, e, 0.05).tolerance_index, 0u);
  EXPECT_EQ(select_optimal_window(kRatios, e, 0.2).tolerance_index, 2u);
}

TEST(InversionOptimalWindow, CurvesThatDoNotRiseChooseTheLargestWindow) {
  const std::vector<double> flat(12, 0.1);
  const OptimalWindow o = select_optimal_window(kRatios, flat);
  EXPECT_EQ(o.tolerance_index, 11u);
  EXPECT_EQ(o.knee_index, 11u);
  std::vector<double> line;
  for (double x : kRatios) line.push_back(x);  // straight rise: no point below the chord
  EXPECT_EQ(select_optimal_window(kRatios, line).knee_index, 11u);
  EXPECT_THROW(select_optimal_window({1.0, 0.5}, {0.1, 0.2}), Error);
  EXPECT_THROW(select_optimal_window({}, {}), Error);
}

TEST(InversionSkeleton, ThinningKeepsAThinLineAndThinsAThickOne) {
  const RasterGeometry g{30, 10, 0.0, 0.0, 1.0};
  std::vector<std::uint8_t> thick(g.size(), 0);
  for (int j = 4; j <= 6; ++j)
    for (int i = 3; i <= 25; ++i) thick[static_cast<std::size_t>(j) * 30 + i] = 1;
  const auto t = thin_mask(thick, 30, 10);
  std::size_t left = 0;
  for (int i = 0; i < 30; ++i) {
    int column = 0;
    for (int j = 0; j < 10; ++j) column += t[static_cast<std::size_t>(j) * 30 + i];
    EXPECT_LE(column, 1) << i;
    left += static_cast<std::size_t>(column);
  }
  EXPECT_GE(left, 15u);
  EXPECT_EQ(thin_mask(t, 30, 10), t);  // a skeleton is its own skeleton
}

TEST(InversionSkeleton, CrossedCracksComeOutAsTwo) {
  const RasterGeometry g{60, 60, 0.0, 0.0, 1.0};
  std::vector<std::uint8_t> m(g.size(), 0);
  draw(m, g, {10, 30}, {50, 30});              // horizontal, 40 long
  draw(m, g, {30, 12}, {30, 48});              // vertical, 36 long
  ASSERT_EQ(extract_cracks(m, g).size(), 1u);  // one component
  SkeletonOptions o;
  o.length = LengthEstimator::centres;
  const auto cracks = skeleton_cracks(m, g, o);
  ASSERT_EQ(cracks.size(), 2u);
  const bool first_h = axial_difference(cracks[0].angle_deg, 0.0) < 45.0;
  const ExtractedCrack& h = first_h ? cracks[0] : cracks[1];
  const ExtractedCrack& v = first_h ? cracks[1] : cracks[0];
  EXPECT_LE(axial_difference(h.angle_deg, 0.0), 1.0);
  EXPECT_LE(axial_difference(v.angle_deg, 90.0), 1.0);
  EXPECT_LE(std::abs(h.length - 40.0), 1.0);
  EXPECT_LE(std::abs(v.length - 36.0), 1.0);
}

}  // namespace
}  // namespace demdfn
