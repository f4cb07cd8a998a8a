// Window sweeps on DEM-DFN samples: a single crack (error curve, optimal window, CSV / PNG /
// JSON outputs) and two nearby collinear cracks that are separate at small windows and
// reported as merged, not as one correct crack, at large ones.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cli_support.hpp"
#include "cracked_sample.hpp"
#include "output/model_summary.hpp"
#include "output/sweep_outputs.hpp"

namespace demdfn {
namespace {

constexpr double kR = 0.5e-3;

TEST(InversionSweep, SingleCrackErrorCurveAndOutputs) {
  const testing::CrackedSample sample =
      testing::cracked_sample({make_segment_fracture({0.0201, 0.01513}, 0.02, 30.0, 1)}, kR);
  SweepOptions opt;
  opt.margin = 2.0 * kR;
  const SweepResult s = run_window_sweep(sample.model, sample.domain, sample.truth, opt);
  ASSERT_EQ(s.points.size(), 12u);
  for (const SweepPoint& p : s.points) {
    std::printf("ratio %.1f spacing %.2f mm: cracks %zu, L_est %.2f mm, error %.3f\n", p.ratio,
                2e3 * p.radius, p.inversion.result.cracks.size(),
                p.inversion.result.estimated_total_length * 1e3, p.error);
    EXPECT_TRUE(p.inversion.result.false_positives.empty()) << p.ratio;
    EXPECT_TRUE(std::isfinite(p.error));
    // Mauldon on the same windows: the crack's two ends lie inside the sample, so n = 2
    // over tangent windows covering it wherever both tips fall in usable windows.
    EXPECT_GT(p.mauldon_m, 0u);
    EXPECT_LE(p.mauldon_n, 2u);
  }
  // Small windows (R_w/2R 0.6 to 0.9; at 0.5 a window holds about one particle and the
  // crack falls apart into pieces): one crack within one spacing of the true length.
  for (std::size_t k = 1; k <= 4; ++k) {
    EXPECT_EQ(s.points[k].inversion.result.cracks.size(), 1u) << s.points[k].ratio;
    EXPECT_LE(s.points[k].error * 0.02, 2.0 * s.points[k].radius) << s.points[k].ratio;
  }
  EXPECT_LE(s.optimal.knee_index, 11u);
  const auto dir = testing::test_dir("inversion_sweep");
  write_sweep_csv(dir / "sweep.csv", s);
  write_sweep_png(dir / "sweep.png", s);
  write_json(dir / "sweep.json", sweep_json(s));
  EXPECT_GT(std::filesystem::file_size(dir / "sweep.png"), 1000u);
  EXPECT_NE(testing::read_file(dir / "sweep.json").find("optimal_ratio_knee"), std::string::npos);
}

TEST(InversionSweep, NearbyCollinearCracksMergeAtLargeWindows) {
  const SweepResult s = testing::small_and_large_windows(testing::two_collinear_cracks(kR), kR);
  const InversionResult& small = s.points[0].inversion.result;
  ASSERT_EQ(small.cracks.size(), 2u);
  EXPECT_TRUE(small.merged_ids.empty());
  EXPECT_EQ(small.fractures[0].status, MatchStatus::matched);
  EXPECT_EQ(small.fractures[1].status, MatchStatus::matched);
  const InversionResult& large = s.points[1].inversion.result;
  ASSERT_EQ(large.cracks.size(), 1u);
  EXPECT_EQ(large.merged_ids, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(large.fractures[0].status, MatchStatus::merged);
  EXPECT_EQ(large.fractures[1].status, MatchStatus::merged);
  EXPECT_TRUE(std::isnan(large.mean_crack_error));
}

TEST(InversionSweep, CrossedCracksSeparateWithTheSkeleton) {
  const testing::CrackedSample sample =
      testing::cracked_sample({make_segment_fracture({0.0201, 0.01513}, 0.02, 0.0, 1),
                               make_segment_fracture({0.0201, 0.01513}, 0.02, 90.0, 2)},
                              kR);
  SweepOptions opt;
  opt.ratios = {0.6, 0.8};
  opt.margin = 2.0 * kR;
  const SweepResult plain = run_window_sweep(sample.model, sample.domain, sample.truth, opt);
  opt.inversion.skeleton = true;
  const SweepResult skel = run_window_sweep(sample.model, sample.domain, sample.truth, opt);
  for (std::size_t k = 0; k < 2; ++k) {
    // Components: one cross, reported as merged.
    EXPECT_EQ(plain.points[k].inversion.result.merged_ids.size(), 2u);
    const InversionResult& r = skel.points[k].inversion.result;
    ASSERT_EQ(r.cracks.size(), 2u) << opt.ratios[k];
    for (const FractureMatch& f : r.fractures) {
      EXPECT_EQ(f.status, MatchStatus::matched) << f.id;
      std::printf("skeleton, ratio %.1f: fracture %lld L_est %.2f mm, error %.3f\n", opt.ratios[k],
                  static_cast<long long>(f.id), f.estimated_length * 1e3, f.error);
      EXPECT_LE(std::abs(f.estimated_length - 0.02), 2.0 * skel.points[k].radius);
    }
  }
}

}  // namespace
}  // namespace demdfn
