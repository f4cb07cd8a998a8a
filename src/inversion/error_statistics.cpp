// Statistics of error draws and the bootstrap interval of the optimal window.
#include "inversion/error_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace demdfn {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> finite(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v)
    if (std::isfinite(x)) out.push_back(x);
  return out;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? kNaN : s / static_cast<double>(v.size());
}
}  // namespace

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(pos);
  if (k + 1 >= v.size()) return v.back();
  return v[k] + (pos - static_cast<double>(k)) * (v[k + 1] - v[k]);
}

ErrorStatistics error_statistics(const std::vector<double>& draws) {
  const std::vector<double> v = finite(draws);
  ErrorStatistics s;
  s.count = v.size();
  s.mean = mean_of(v);
  double ss = 0.0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = v.empty()       ? kNaN
          : v.size() == 1 ? 0.0
                          : std::sqrt(ss / static_cast<double>(v.size() - 1));
  s.p10 = quantile(v, 0.1);
  s.p90 = quantile(v, 0.9);
  return s;
}

OptimumWithInterval optimum_with_interval(const std::vector<double>& x,
                                          const std::vector<std::vector<double>>& draws,
                                          double tolerance, const BootstrapOptions& options) {
  if (draws.size() != x.size()) throw Error("optimal window: need the draws of every window size");
  std::vector<std::vector<double>> kept;
  std::vector<double> mean;
  for (const std::vector<double>& d : draws) {
    kept.push_back(finite(d));
    mean.push_back(mean_of(kept.back()));
  }
  OptimumWithInterval out;
  out.mean_curve = select_optimal_window(x, mean, tolerance);
  out.censored = out.mean_curve.tolerance_index + 1 == x.size();
  std::vector<double> tol, knee;
  Rng rng(options.seed);
  std::vector<double> curve(x.size());
  for (std::size_t r = 0; r < options.replicates; ++r) {
    for (std::size_t k = 0; k < x.size(); ++k) {
      const std::vector<double>& d = kept[k];
      double s = 0.0;
      for (std::size_t n = 0; n < d.size(); ++n)
        s += d[static_cast<std::size_t>(rng.uniform() * static_cast<double>(d.size()))];
      curve[k] = d.empty() ? kNaN : s / static_cast<double>(d.size());
    }
    const OptimalWindow o = select_optimal_window(x, curve, tolerance);
    tol.push_back(x[o.tolerance_index]);
    knee.push_back(x[o.knee_index]);
  }
  const double tail = 0.5 * (1.0 - options.level);
  // Order statistics, not interpolated: the ends are window sizes that were tested.
  const auto interval = [&](std::vector<double> v, std::size_t at) {
    if (v.empty()) return OptimumInterval{x[at], x[at]};
    std::sort(v.begin(), v.end());
    const double last = static_cast<double>(v.size() - 1);
    return OptimumInterval{v[static_cast<std::size_t>(std::floor(tail * last))],
                           v[static_cast<std::size_t>(std::ceil((1.0 - tail) * last))]};
  };
  out.tolerance = interval(tol, out.mean_curve.tolerance_index);
  out.knee = interval(knee, out.mean_curve.knee_index);
  return out;
}

}  // namespace demdfn
