// Trace- and branch-length distributions fitted as fractopo does with the `powerlaw` package
// (Clauset, Shalizi & Newman 2009; Alstott et al. 2014), continuous models above a cut-off
// x_min chosen for the power law:
//   power law    p(x) = (a - 1) / x_min (x / x_min)^-a, a = 1 + n / sum ln(x_i / x_min), sd
//                (a - 1) / sqrt(n); x_min is the data value minimising the Kolmogorov-Smirnov
//                distance D of the power law fitted above it;
//   lognormal    p(x) = lognormal(mu, sigma) / (1 - F(x_min)), maximum likelihood
//                (Nelder-Mead on mu, log sigma);
//   exponential  p(x) = lambda exp(-lambda (x - x_min)), lambda = 1 / (mean - x_min).
// For each: the log-likelihood and D above x_min; and Vuong's test between two models (the
// normalised log-likelihood ratio R, positive when the first fits better, and its two-sided
// p-value erfc(|R| / sqrt 2)), as powerlaw's distribution_compare(normalized_ratio=True).
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

namespace demdfn {

struct ModelFit {
  double loglikelihood = 0.0;
  double ks_distance = 0.0;
};

struct PowerLawFit : ModelFit {
  double alpha = 0.0, sigma = 0.0;  // p(x) ~ x^-alpha; sigma: standard error of alpha
};
struct LognormalFit : ModelFit {
  double mu = 0.0, sigma = 0.0;  // of ln x
};
struct ExponentialFit : ModelFit {
  double lambda = 0.0;
};

struct ModelComparison {
  double ratio = 0.0;    // R: > 0 favours the first model
  double p_value = 1.0;  // of the sign of R
};

struct LengthFits {
  std::size_t count = 0;      // all lengths
  std::size_t tail = 0;       // lengths >= x_min
  double x_min = 0.0;         // the cut-off
  double cut_fraction = 0.0;  // share of the lengths below x_min
  PowerLawFit power_law;
  LognormalFit lognormal;
  ExponentialFit exponential;
  ModelComparison power_law_vs_lognormal, power_law_vs_exponential, lognormal_vs_exponential;

  double power_law_ccdf(double x) const;  // P(X >= x | X >= x_min)
  double lognormal_ccdf(double x) const;
  double exponential_ccdf(double x) const;
};

// Fits the positive lengths (others are ignored); x_min is searched unless given. None for
// fewer than 3 lengths above the cut-off or when all are equal.
std::optional<LengthFits> fit_lengths(const std::vector<double>& lengths,
                                      std::optional<double> x_min = std::nullopt);

}  // namespace demdfn
