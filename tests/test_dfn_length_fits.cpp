// Length-distribution fits (dfn/length_fits.hpp): closed forms on samples drawn at exact
// quantiles of known distributions, and fractopo's published fits of the KB7 sample's first
// 50 traces and their branches (its regression data, rounded to 0.01).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "dfn/fracture_io.hpp"
#include "dfn/length_fits.hpp"
#include "dfn/topology.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

// x_k = F^-1((k + 0.5) / n): a sample whose empirical distribution is the model's, closely.
std::vector<double> quantiles(int n, double (*inverse)(double)) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(inverse((k + 0.5) / n));
  return v;
}

TEST(DfnLengthFits, PowerLawWithAGivenCutOffRecoversItsExponent) {
  // p(x) ~ x^-2.5 above x_min = 1: F^-1(u) = (1 - u)^(-1 / 1.5).
  const auto v = quantiles(4000, [](double u) { return std::pow(1.0 - u, -1.0 / 1.5); });
  const auto f = fit_lengths(v, 1.0);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->tail, 4000u);
  EXPECT_NEAR(f->power_law.alpha, 2.5, 0.01);
  EXPECT_NEAR(f->power_law.sigma, 1.5 / std::sqrt(4000.0), 1e-3);
  EXPECT_LT(f->power_law.ks_distance, 0.01);
  EXPECT_GT(f->power_law_vs_exponential.ratio, 3.0);  // the power law fits far better
  EXPECT_LT(f->power_law_vs_exponential.p_value, 0.01);
  // The searched cut-off of a pure power law stays near its start.
  const auto searched = fit_lengths(v);
  ASSERT_TRUE(searched.has_value());
  EXPECT_LT(searched->x_min, 1.5);
  EXPECT_NEAR(searched->power_law.alpha, 2.5, 0.1);
}

TEST(DfnLengthFits, ExponentialAndLognormalRecoverTheirParameters) {
  // Exponential of rate 2 above 0.5: F^-1(u) = 0.5 - ln(1 - u) / 2; lambda = 1 / (mean - x_min).
  const auto e = quantiles(4000, [](double u) { return 0.5 - std::log(1.0 - u) / 2.0; });
  const auto fe = fit_lengths(e, 0.5);
  ASSERT_TRUE(fe.has_value());
  EXPECT_NEAR(fe->exponential.lambda, 2.0, 0.01);
  EXPECT_LT(fe->exponential.ks_distance, 0.01);
  EXPECT_GT(fe->lognormal_vs_exponential.ratio, -10.0);
  // Lognormal mu = 0.3, sigma = 0.6, whole (x_min below every value): the plain MLE.
  const auto g = quantiles(4000, [](double u) {
    // Inverse normal CDF by bisection on erfc.
    double lo = -10, hi = 10;
    for (int k = 0; k < 200; ++k) {
      const double m = 0.5 * (lo + hi);
      (0.5 * std::erfc(-m / std::numbers::sqrt2) < u ? lo : hi) = m;
    }
    return std::exp(0.3 + 0.6 * 0.5 * (lo + hi));
  });
  const auto fg = fit_lengths(g, 1e-9);
  ASSERT_TRUE(fg.has_value());
  EXPECT_NEAR(fg->lognormal.mu, 0.3, 0.005);
  EXPECT_NEAR(fg->lognormal.sigma, 0.6, 0.005);
  EXPECT_LT(fg->lognormal.ks_distance, 0.01);
  EXPECT_GT(fg->lognormal_vs_exponential.ratio, 0.0);
}

TEST(DfnLengthFits, TooFewOrEqualLengthsHaveNoFit) {
  EXPECT_FALSE(fit_lengths({1.0, 2.0}).has_value());
  EXPECT_FALSE(fit_lengths({3.0, 3.0, 3.0, 3.0}).has_value());
  EXPECT_FALSE(fit_lengths({-1.0, 0.0, 2.0, 5.0}).has_value());  // two positive values
}

// fractopo (tests/analysis/test_network/
// test_network_traces5_area5_KB7_Z_coords_True_True_0_001_False_False_False_.yml): the first
// 50 KB7 traces in the KB7 area, snap 0.001 m, fitted by the powerlaw package.
TEST(DfnLengthFits, Kb7FirstFiftyTracesMatchFractopo) {
  const std::string dir = test::shared_dir() + "/data/fractopo/";
  if (!std::filesystem::exists(dir + "KB7_traces.geojson"))
    GTEST_SKIP() << "shared data not found at " << dir;
  FractureSet traces = read_fractures(dir + "KB7_traces.geojson");
  traces.fractures.resize(50);
  TopologyOptions o;
  o.tolerance = 0.001;
  o.area = read_fractures(dir + "KB7_area.geojson").domain;
  const Topology t = build_topology(traces, o);
  std::vector<double> tl, bl;
  for (const Fracture& f : t.traces.fractures) tl.push_back(f.length());
  for (const TopologyBranch& b : t.branches) bl.push_back(b.length);
  const auto ft = fit_lengths(tl), fb = fit_lengths(bl);
  ASSERT_TRUE(ft && fb);
  const double r = 0.005;  // the published values are rounded to 0.01
  EXPECT_NEAR(ft->x_min, 0.48, r);
  EXPECT_NEAR(ft->cut_fraction, 0.28, r);
  EXPECT_NEAR(ft->power_law.alpha, 2.07, r);
  EXPECT_NEAR(ft->power_law.sigma, 0.18, r);
  EXPECT_NEAR(ft->power_law.ks_distance, 0.10, r);
  EXPECT_NEAR(ft->lognormal.mu, -1.35, r);
  EXPECT_NEAR(ft->lognormal.sigma, 1.42, r);
  EXPECT_NEAR(ft->lognormal.ks_distance, 0.12, r);
  EXPECT_NEAR(ft->lognormal.loglikelihood, -39.55, r);
  EXPECT_NEAR(ft->exponential.lambda, 0.85, r);
  EXPECT_NEAR(ft->exponential.ks_distance, 0.16, r);
  EXPECT_NEAR(ft->exponential.loglikelihood, -41.93, r);
  EXPECT_NEAR(ft->power_law_vs_lognormal.ratio, -1.01, r);
  EXPECT_NEAR(ft->power_law_vs_lognormal.p_value, 0.31, r);
  EXPECT_NEAR(ft->power_law_vs_exponential.ratio, 0.44, r);
  EXPECT_NEAR(ft->power_law_vs_exponential.p_value, 0.66, r);
  EXPECT_NEAR(ft->lognormal_vs_exponential.ratio, 1.18, r);
  EXPECT_NEAR(ft->lognormal_vs_exponential.p_value, 0.24, r);
  EXPECT_NEAR(fb->x_min, 0.53, r);
  EXPECT_NEAR(fb->cut_fraction, 0.56, r);
  EXPECT_NEAR(fb->power_law.alpha, 2.39, r);
  EXPECT_NEAR(fb->power_law.sigma, 0.22, r);
  EXPECT_NEAR(fb->power_law.ks_distance, 0.11, r);
  EXPECT_NEAR(fb->lognormal.mu, -0.98, r);
  EXPECT_NEAR(fb->lognormal.sigma, 1.05, r);
  EXPECT_NEAR(fb->lognormal.loglikelihood, -29.08, r);
  EXPECT_NEAR(fb->exponential.lambda, 1.28, r);
  EXPECT_NEAR(fb->exponential.loglikelihood, -30.02, r);
  EXPECT_NEAR(fb->power_law_vs_exponential.ratio, -0.14, r);
  EXPECT_NEAR(fb->lognormal_vs_exponential.p_value, 0.48, r);
}

}  // namespace
}  // namespace demdfn
