// The error of a window size as a distribution (SPEC section 6, error statistics): the draws
// are the errors of one state measured on several grid phases (and, in a study, of several
// packing realisations); the curve is their mean, the spread their standard deviation and
// their 10-90 % band. The optimum of the mean curve gets a bootstrap interval: the draws of
// each window size resampled with replacement, the criterion applied to each resampled mean
// curve, the central 90 % of the optima. A tolerance optimum at the largest window tested is
// censored: every window passed, the optimum is that size or larger.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "inversion/optimal_window.hpp"

namespace demdfn {

struct ErrorStatistics {
  std::size_t count = 0;                               // finite draws
  double mean = 0.0, std = 0.0, p10 = 0.0, p90 = 0.0;  // NaN without finite draws
};

// Quantile q in [0, 1] of the values by linear interpolation between order statistics; NaN
// for an empty list.
double quantile(std::vector<double> values, double q);
// Over the finite draws (std: sample standard deviation, 0 for one draw).
ErrorStatistics error_statistics(const std::vector<double>& draws);

struct BootstrapOptions {
  std::size_t replicates = 400;
  double level = 0.9;      // central fraction of the replicate optima
  std::uint64_t seed = 1;  // fixed: the interval is part of a deterministic result
};

struct OptimumInterval {
  double lo = 0.0, hi = 0.0;  // window sizes x
};

struct OptimumWithInterval {
  OptimalWindow mean_curve;  // both criteria on the mean curve
  OptimumInterval tolerance, knee;
  bool censored = false;  // the tolerance optimum is the largest window tested
};

// draws[k]: the draws at window size x[k]. Throws demdfn::Error like select_optimal_window,
// or when a window size has no draw.
OptimumWithInterval optimum_with_interval(const std::vector<double>& x,
                                          const std::vector<std::vector<double>>& draws,
                                          double tolerance, const BootstrapOptions& options = {});

}  // namespace demdfn
