// The deficit-profile crack length estimator (inversion/crack_ends.hpp) on straight cracks in a
// hexagonal lattice: every dip from 0 to 90 degrees and every window size R_w/2R from 0.5 to
// 1.6, averaged over grid phases and eight placements of the crack against the lattice (whose
// links quantise a tip to about one link spacing whatever the estimator; the tips sweep two
// link lengths). Where the crack is resolved (one component, matched, no false positive) the
// mean relative length error (the bias) stays below 0.02 and the mean absolute error below
// 0.03, and the bias is smaller than the extent estimator's (earlier versions), which
// overestimates by about the reach of a window beyond the tips. Also: the calibration a window
// sees at a straight crack tip (half the plateau), and merged cracks still reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "coupling/fracture_coupling.hpp"
#include "cracked_sample.hpp"
#include "inversion/window_sweep.hpp"
#include "model_fixtures.hpp"

namespace demdfn {
namespace {

constexpr double kR = 0.5e-3, kL = 0.02, kW = 0.05;
constexpr int kPlacements = 8;

struct ErrorTally {
  double sum = 0.0, abs_sum = 0.0, square_sum = 0.0;
  int resolved = 0, maps = 0;
  double bias() const { return sum / resolved; }
  double spread() const {
    return std::sqrt(std::max(0.0, square_sum / resolved - bias() * bias()));
  }
};

TEST(CrackEnds, StraightCracksAtEveryDipAndWindowSize) {
  const Model lattice =
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, kW, kW, kR));
  const std::vector<double> ratios = default_window_ratios();
  for (double dip = 0.0; dip <= 90.0; dip += 15.0) {
    std::vector<ErrorTally> deficit(ratios.size()), extent(ratios.size());
    const double a = dip * std::numbers::pi / 180.0;
    const Vec2 u{std::cos(a), std::sin(a)}, n{-u.y, u.x};
    for (int placement = 0; placement < kPlacements; ++placement) {
      // The tips sweep two link lengths along the crack, and the crack a link length across.
      Model m = lattice;
      FractureSet truth;
      const double along = (placement + 0.5) / kPlacements * 4.0 * kR;
      const double across = std::fmod(placement * 0.618034, 1.0) * 2.0 * kR;
      const Vec2 centre = Vec2{0.0243, 0.0247} + along * u + across * n;
      truth.fractures.push_back(make_segment_fracture(centre, kL, dip, 1));
      couple_fractures(m, truth);
      for (LengthEstimator e :
           {LengthEstimator::deficit_profile, LengthEstimator::centres_plus_spacing}) {
        SweepOptions o;
        o.margin = 2.0 * kR;
        o.phases = 2;
        o.inversion.length = e;
        const SweepResult s = run_window_sweep(m, Domain::rectangle(0, 0, kW, kW), truth, o);
        auto& tallies = e == LengthEstimator::deficit_profile ? deficit : extent;
        for (std::size_t k = 0; k < s.points.size(); ++k)
          for (const SweepDraw& d : s.points[k].draws) {
            ++tallies[k].maps;
            if (d.cracks != 1 || d.merged || d.missed || d.false_positives) continue;
            const double err = (d.estimated_length - kL) / kL;
            ++tallies[k].resolved;
            tallies[k].sum += err;
            tallies[k].abs_sum += std::abs(err);
            tallies[k].square_sum += err * err;
          }
      }
    }
    for (std::size_t k = 0; k < ratios.size(); ++k) {
      const ErrorTally& d = deficit[k];
      const ErrorTally& x = extent[k];
      std::printf(
          "dip %2.0f R_w/2R %.1f: deficit profile bias %+.4f, spread %.4f, mean |error| "
          "%.4f (%d of %d maps resolved); extent bias %+.4f, spread %.4f\n",
          dip, ratios[k], d.bias(), d.spread(), d.abs_sum / d.resolved, d.resolved, d.maps,
          x.bias(), x.spread());
      // Resolved in most maps from R_w/2R = 0.6 up; at 0.5 a window holds about one disk and
      // inclined cracks fall apart into pieces (split), on some grids or on all.
      if (ratios[k] < 0.55 && d.resolved == 0) continue;
      ASSERT_GE(d.resolved, ratios[k] < 0.55 ? 1 : d.maps * 3 / 4) << dip << " " << ratios[k];
      // The mean relative error (signed: the bias over grid phases and placements) below 0.02;
      // single placements scatter by about one removed link of the crack's 40-47 (2 %), the
      // resolution of any estimate from link counts at L/2R = 20, so the mean absolute error
      // is held to 0.03.
      EXPECT_LT(std::abs(d.sum / d.resolved), 0.02) << "dip " << dip << ", R_w/2R " << ratios[k];
      EXPECT_LT(d.abs_sum / d.resolved, 0.03) << "dip " << dip << ", R_w/2R " << ratios[k];
      EXPECT_LT(std::abs(d.sum / d.resolved), std::abs(x.sum / x.resolved))
          << "dip " << dip << ", R_w/2R " << ratios[k];
    }
  }
}

TEST(CrackEnds, AWindowCentredOnAStraightTipSeesHalfThePlateau) {
  // The calibration of the estimator: a window of radius R_w centred on the tip of a straight
  // crack lacks half of what a window centred well inside it lacks (the response of a window
  // to the crack is symmetric about its centre). Averaged over window positions along the
  // crack and over placements of the crack against the lattice, so that the lattice's period
  // does not decide.
  const Model lattice =
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, kW, kW, kR));
  for (double dip : {0.0, 30.0, 90.0})
    for (double ratio : {0.8, 1.2, 1.6}) {
      double tip = 0.0, inside = 0.0;
      for (int placement = 0; placement < 8; ++placement) {
        Model m = lattice;
        FractureSet truth;
        const Vec2 c{0.0231 + 4e-3 * std::fmod(placement * 0.618034, 1.0),
                     0.0229 + 4e-3 * std::fmod(placement * 0.754878, 1.0)};
        truth.fractures.push_back(make_segment_fracture(c, kL, dip, 1));
        couple_fractures(m, truth);
        const WindowMeasurer measurer(m);
        const double rw = window_radius_from_ratio(ratio, kR);
        const double a = dip * std::numbers::pi / 180.0;
        const Vec2 u{std::cos(a), std::sin(a)};
        const auto deficit = [&](double t) {
          const WindowMeasurement w = measurer.measure_value({c + t * u, rw});
          return static_cast<double>(w.members()) * (6.0 - w.value);
        };
        for (int k = 0; k < 16; ++k) {
          // The two tips (+-L/2) and two interior points, each shifted along the crack by up
          // to two link spacings.
          const double shift = (k + 0.5) / 16.0 * 4.0 * kR - 2.0 * kR;
          tip += deficit(0.5 * kL + shift) + deficit(-0.5 * kL - shift);
          inside += deficit(shift) + deficit(0.25 * kL + shift);
        }
      }
      // The lattice's discreteness leaves a few per cent.
      EXPECT_NEAR(tip / inside, 0.5, 0.1) << "dip " << dip << ", R_w/2R " << ratio;
    }
}

TEST(CrackEnds, MergedCracksAreStillReported) {
  const testing::CrackedSample sample = testing::two_collinear_cracks(kR);
  const Model& m = sample.model;
  const FractureSet& truth = sample.truth;
  InversionOptions deficit;
  deficit.length = LengthEstimator::deficit_profile;
  const SweepResult s = testing::small_and_large_windows(sample, kR, deficit);
  const InversionResult& small = s.points[0].inversion.result;
  ASSERT_EQ(small.cracks.size(), 2u);
  for (const FractureMatch& f : small.fractures) {
    EXPECT_EQ(f.status, MatchStatus::matched);
    EXPECT_LT(f.error, 0.05) << f.id;
  }
  const InversionResult& large = s.points[1].inversion.result;
  ASSERT_EQ(large.cracks.size(), 1u);
  EXPECT_EQ(large.merged_ids, (std::vector<std::int64_t>{1, 2}));
  // A merged component counts once: about the pair's span against their total length.
  EXPECT_GT(s.points[1].error, 0.0);
  // Without a model to probe, the estimator cannot run.
  const WindowLayout l = grid_layout(sample.domain, {1e-3, 0.0, 2.0 * kR});
  const CoordinationMap map = measure_map(m, l);
  InversionOptions io;
  io.length = LengthEstimator::deficit_profile;
  EXPECT_THROW(invert_map(map, truth, io), Error);
}

}  // namespace
}  // namespace demdfn
