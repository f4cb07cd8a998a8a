// Baecher generator and its distributions: moments and Kolmogorov-Smirnov distances of the
// sampled lengths, von Mises moments, set proportions and intensities, each over many seeds
// and within a stated statistical tolerance (4 standard errors unless said otherwise).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dfn/baecher.hpp"
#include "dfn/clip.hpp"
#include "dfn/statistics.hpp"

namespace demdfn {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> lengths_over_seeds(const LengthDistribution& d, int seeds, int per_seed) {
  std::vector<double> all;
  for (int s = 1; s <= seeds; ++s) {
    BaecherParams p;
    p.stop = BaecherParams::Stop::count;
    p.count = static_cast<std::uint64_t>(per_seed);
    p.length = d;
    p.truncate = false;  // keep the sampled lengths
    p.seed = static_cast<std::uint64_t>(s);
    for (const auto& f : generate_baecher(p, Domain::rectangle(0, 0, 100, 100)).fractures)
      all.push_back(f.length());
  }
  return all;
}

double ks_distance(std::vector<double> x, const LengthDistribution& d) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double dmax = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double F = d.cdf(x[k]);
    dmax = std::max({dmax, std::abs(F - static_cast<double>(k) / n),
                     std::abs(static_cast<double>(k + 1) / n - F)});
  }
  return dmax;
}

void check_lengths(const LengthDistribution& d) {
  const auto x = lengths_over_seeds(d, 10, 1000);
  const SummaryStats s = summarise(x);
  const double n = static_cast<double>(x.size());
  const double sd = std::sqrt(d.variance());
  // Mean: 4 standard errors. Sd: 6 % (the standard error of a sample sd is about
  // sd sqrt((kurtosis - 1) / 4n), below 1.5 % here for every distribution tested).
  EXPECT_NEAR(s.mean, d.expected(), 4.0 * sd / std::sqrt(n) + 1e-12) << d.describe();
  EXPECT_NEAR(s.sd, sd, 0.06 * sd + 1e-12) << d.describe();
  // KS: critical value at the 0.1 % level is 1.95 / sqrt(n).
  EXPECT_LT(ks_distance(x, d), 1.95 / std::sqrt(n)) << d.describe();
  // Lengths are measured from the end points: allow for their rounding.
  EXPECT_GE(s.min, (d.kind == LengthDistribution::Kind::constant ? d.value : d.min) * (1 - 1e-12));
  if (std::isfinite(d.upper_bound())) {
    EXPECT_LE(s.max, d.upper_bound() * (1 + 1e-12));
  }
}

TEST(DfnBaecher, LengthDistributionsMatchTheirMomentsAndCdf) {
  check_lengths(LengthDistribution::uniform(1.0, 3.0));
  check_lengths(LengthDistribution::exponential(2.0));
  check_lengths(LengthDistribution::exponential(2.0, 0.5, 6.0));
  check_lengths(LengthDistribution::lognormal(2.0, 0.8));
  check_lengths(LengthDistribution::lognormal(2.0, 1.0, 0.5, 8.0));
  check_lengths(LengthDistribution::power_law(2.5, 0.5, 10.0));
  check_lengths(LengthDistribution::power_law(1.0, 0.5, 10.0));
  const auto c = lengths_over_seeds(LengthDistribution::constant(1.5), 2, 100);
  for (double v : c) EXPECT_NEAR(v, 1.5, 1e-12);
}

TEST(DfnBaecher, LognormalParametersAreThoseOfTheLength) {
  const LengthDistribution d = LengthDistribution::lognormal(3.0, 1.5);
  EXPECT_DOUBLE_EQ(d.expected(), 3.0);
  EXPECT_DOUBLE_EQ(d.variance(), 2.25);
  // The truncated moments use quadrature: check it on the untruncated case by a wide bound.
  const LengthDistribution w = LengthDistribution::lognormal(3.0, 1.5, 1e-9, 1e4);
  EXPECT_NEAR(w.expected(), 3.0, 1e-6);
  EXPECT_NEAR(w.variance(), 2.25, 1e-4);
}

TEST(DfnVonMises, SamplerMatchesBesselMoments) {
  // E[cos t] = I1(k)/I0(k), E[cos 2t] = I2(k)/I0(k), E[sin t] = 0.
  for (double kappa : {0.3, 1.0, 4.0, 30.0, 500.0}) {
    Rng rng(static_cast<std::uint64_t>(kappa * 100));
    const int n = 40000;
    double c1 = 0, c2 = 0, s1 = 0;
    for (int k = 0; k < n; ++k) {
      const double t = sample_von_mises(rng, kappa);
      ASSERT_GT(t, -kPi - 1e-12);
      ASSERT_LE(t, kPi + 1e-12);
      c1 += std::cos(t);
      c2 += std::cos(2 * t);
      s1 += std::sin(t);
    }
    const double i0 = std::cyl_bessel_i(0.0, kappa), a1 = std::cyl_bessel_i(1.0, kappa) / i0,
                 a2 = std::cyl_bessel_i(2.0, kappa) / i0;
    // Standard errors: sd of cos t <= 1/sqrt(2) and shrinks with kappa; use the exact ones.
    const double var1 = 0.5 * (1 + a2) - a1 * a1;
    const double var2 = 0.5 * (1 + std::cyl_bessel_i(4.0, kappa) / i0) - a2 * a2;
    const double vs = 0.5 * (1 - a2);
    EXPECT_NEAR(c1 / n, a1, 4 * std::sqrt(var1 / n) + 1e-12) << kappa;
    EXPECT_NEAR(c2 / n, a2, 4 * std::sqrt(var2 / n) + 1e-12) << kappa;
    EXPECT_NEAR(s1 / n, 0.0, 4 * std::sqrt(vs / n) + 1e-12) << kappa;
  }
}

TEST(DfnBaecher, OrientationSetsHaveTheirProportionsAndMeans) {
  BaecherParams p;
  p.stop = BaecherParams::Stop::count;
  p.count = 2000;
  p.length = LengthDistribution::constant(1.0);
  OrientationSet a, b;
  a.weight = 0.3;
  a.orientation = OrientationDistribution::von_mises(30.0, 20.0);
  b.weight = 0.7;
  b.orientation = OrientationDistribution::von_mises(120.0, 20.0);
  b.id = 5;
  p.sets = {a, b};
  std::size_t in_b = 0, total = 0;
  double ca = 0, sa = 0, cb = 0, sb = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    p.seed = seed;
    for (const auto& f : generate_baecher(p, Domain::rectangle(0, 0, 50, 50)).fractures) {
      ++total;
      const double t = 2.0 * f.orientation_deg() * kPi / 180.0;
      if (f.set == 5) {
        ++in_b;
        cb += std::cos(t - 2 * 120.0 * kPi / 180.0);
        sb += std::sin(t - 2 * 120.0 * kPi / 180.0);
      } else {
        ASSERT_EQ(f.set, 0);
        ca += std::cos(t - 2 * 30.0 * kPi / 180.0);
        sa += std::sin(t - 2 * 30.0 * kPi / 180.0);
      }
    }
  }
  const double frac = static_cast<double>(in_b) / static_cast<double>(total);
  EXPECT_NEAR(frac, 0.7, 4 * std::sqrt(0.21 / static_cast<double>(total)));
  // Axial check on doubled angles: E[cos 2(theta - mu)] = I2(k)/I0(k), E[sin ...] = 0.
  const double a2 = std::cyl_bessel_i(2.0, 20.0) / std::cyl_bessel_i(0.0, 20.0);
  const double na = static_cast<double>(total - in_b), nb = static_cast<double>(in_b);
  EXPECT_NEAR(ca / na, a2, 4 * 0.25 / std::sqrt(na));
  EXPECT_NEAR(cb / nb, a2, 4 * 0.25 / std::sqrt(nb));
  EXPECT_NEAR(sa / na, 0.0, 4 * 0.35 / std::sqrt(na));
  EXPECT_NEAR(sb / nb, 0.0, 4 * 0.35 / std::sqrt(nb));
}

TEST(DfnBaecher, UniformOrientationHasUniformAxialMoments) {
  BaecherParams p;
  p.stop = BaecherParams::Stop::count;
  p.count = 20000;
  p.length = LengthDistribution::constant(1.0);
  const auto set = generate_baecher(p, Domain::rectangle(0, 0, 100, 100));
  std::vector<double> a;
  for (const auto& f : set.fractures) a.push_back(f.orientation_deg());
  const SummaryStats s = summarise(a);
  const double n = static_cast<double>(a.size());
  EXPECT_NEAR(s.mean, 90.0, 4 * (180 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(s.sd, 180 / std::sqrt(12.0), 1.0);
  EXPECT_GE(s.min, 0.0);
  EXPECT_LT(s.max, 180.0);
}

TEST(DfnBaecher, PoissonIntensityGivesUnbiasedP21WithAMargin) {
  // Centres in the domain grown by L/2 and truncation: every fracture piece that can reach
  // the domain is generated, so E[P21] = intensity x mean length exactly.
  const double lambda = 5.0;
  BaecherParams p;
  p.stop = BaecherParams::Stop::poisson;
  p.intensity = lambda;
  p.length = LengthDistribution::uniform(0.5, 1.5);
  p.margin = 0.75;
  const Domain d = Domain::rectangle(0, 0, 10, 10);
  const int seeds = 40;
  double sum = 0.0, sum2 = 0.0;
  for (int s = 1; s <= seeds; ++s) {
    p.seed = static_cast<std::uint64_t>(s);
    BaecherReport rep;
    const FractureSet set = generate_baecher(p, d, &rep);
    double len = 0.0;
    for (const auto& f : set.fractures) {
      ASSERT_NEAR(length_inside(f, d), f.length(), 1e-12);  // truncated
      len += f.length();
    }
    EXPECT_NEAR(rep.p21, len / d.area(), 1e-12);
    sum += rep.p21;
    sum2 += rep.p21 * rep.p21;
  }
  const double mean = sum / seeds;
  const double sd = std::sqrt((sum2 - seeds * mean * mean) / (seeds - 1));
  EXPECT_NEAR(mean, lambda * 1.0, 4 * sd / std::sqrt(seeds));
  EXPECT_LT(std::abs(mean - lambda) / lambda, 0.03);
}

TEST(DfnBaecher, TargetsAndCountsStopWhereTheySay) {
  const Domain d = Domain::rectangle(0, 0, 10, 10);
  BaecherParams p;
  p.length = LengthDistribution::uniform(0.5, 1.5);
  p.stop = BaecherParams::Stop::p21;
  p.target = 3.0;
  BaecherReport rep;
  generate_baecher(p, d, &rep);
  EXPECT_GE(rep.p21, 3.0);
  EXPECT_LT(rep.p21, 3.0 + 1.5 / d.area());
  p.stop = BaecherParams::Stop::p20;
  p.target = 2.345;
  EXPECT_EQ(generate_baecher(p, d, &rep).size(), 235u);
  p.stop = BaecherParams::Stop::count;
  p.count = 77;
  p.margin = 2.0;  // some drawn fractures miss the domain and are redrawn
  const FractureSet s = generate_baecher(p, d, &rep);
  EXPECT_EQ(s.size(), 77u);
  EXPECT_EQ(rep.drawn, 77u + rep.missed_domain);
  for (std::size_t k = 0; k < s.size(); ++k)
    EXPECT_EQ(s.fractures[k].id, static_cast<std::int64_t>(k));
}

TEST(DfnBaecher, CircleDomainKeepsFracturesInside) {
  BaecherParams p;
  p.stop = BaecherParams::Stop::count;
  p.count = 500;
  p.length = LengthDistribution::exponential(1.0);
  const Domain c = Domain::circle({1, 2}, 3.0);
  for (const auto& f : generate_baecher(p, c).fractures)
    for (Vec2 q : f.points) EXPECT_LE(std::hypot(q.x - 1, q.y - 2), 3.0 + 1e-12);
}

TEST(DfnBaecher, SameSeedSameSetOtherSeedOtherSet) {
  BaecherParams p;
  p.stop = BaecherParams::Stop::count;
  p.count = 50;
  p.length = LengthDistribution::lognormal(1.0, 0.5);
  const Domain d = Domain::rectangle(0, 0, 10, 10);
  p.seed = 9;
  const auto a = generate_baecher(p, d), b = generate_baecher(p, d);
  p.seed = 10;
  const auto c = generate_baecher(p, d);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.fractures[k].points[0].x, b.fractures[k].points[0].x);
    EXPECT_EQ(a.fractures[k].points[1].y, b.fractures[k].points[1].y);
  }
  EXPECT_NE(a.fractures[0].points[0].x, c.fractures[0].points[0].x);
}

TEST(DfnBaecher, InvalidParametersAreRejectedWithTheRule) {
  const Domain d = Domain::rectangle(0, 0, 1, 1);
  BaecherParams p;
  p.intensity = -1;
  try {
    generate_baecher(p, d);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("intensity"), std::string::npos) << e.what();
  }
  p.intensity = 1;
  p.length = LengthDistribution::uniform(2, 1);
  EXPECT_THROW(generate_baecher(p, d), Error);
  p.length = LengthDistribution::exponential(1.0, 50.0, 60.0);  // keeps ~e^-50
  EXPECT_THROW(generate_baecher(p, d), Error);
  p.length = LengthDistribution::constant(1);
  p.sets = {OrientationSet{}};
  p.sets[0].orientation = OrientationDistribution::von_mises(0, -1);
  EXPECT_THROW(generate_baecher(p, d), Error);
}

}  // namespace
}  // namespace demdfn
