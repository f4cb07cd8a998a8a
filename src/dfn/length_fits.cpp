// Length-distribution fits (see length_fits.hpp). The KS distance follows powerlaw's
// definition, max_i |F(x_i) - i / n| over the sorted tail (i from 0), so that the cut-off and
// the distances are the ones fractopo reports.
#include "dfn/length_fits.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

namespace demdfn {

namespace {

double ks_distance(const std::vector<double>& tail, const std::function<double(double)>& cdf) {
  double d = 0.0;
  const double n = static_cast<double>(tail.size());
  for (std::size_t i = 0; i < tail.size(); ++i)
    d = std::max(d, std::abs(cdf(tail[i]) - static_cast<double>(i) / n));
  return d;
}

double power_law_alpha(const std::vector<double>& tail, double x_min) {
  double s = 0.0;
  for (double x : tail) s += std::log(x / x_min);
  return 1.0 + static_cast<double>(tail.size()) / s;
}

double lognormal_cdf(double x, double mu, double sigma) {
  return 0.5 * std::erfc(-(std::log(x) - mu) / (sigma * std::numbers::sqrt2));
}

double lognormal_logpdf(double x, double mu, double sigma, double x_min) {
  const double z = (std::log(x) - mu) / sigma;
  const double tail_mass = 0.5 * std::erfc((std::log(x_min) - mu) / (sigma * std::numbers::sqrt2));
  return -std::log(x) - std::log(sigma) - 0.5 * std::log(2.0 * std::numbers::pi) - 0.5 * z * z -
         std::log(tail_mass);
}

// Nelder-Mead simplex minimisation in two dimensions (standard coefficients).
std::array<double, 2> minimise(const std::function<double(std::array<double, 2>)>& f,
                               std::array<double, 2> start, double step) {
  using P = std::array<double, 2>;
  std::array<P, 3> s{start, P{start[0] + step, start[1]}, P{start[0], start[1] + step}};
  std::array<double, 3> v{f(s[0]), f(s[1]), f(s[2])};
  for (int it = 0; it < 2000; ++it) {
    std::array<int, 3> o{0, 1, 2};
    std::sort(o.begin(), o.end(), [&](int a, int b) { return v[a] < v[b]; });
    const P best = s[o[0]], mid = s[o[1]], worst = s[o[2]];
    if (std::abs(v[o[2]] - v[o[0]]) < 1e-12 &&
        std::hypot(worst[0] - best[0], worst[1] - best[1]) < 1e-10)
      break;
    const P c{0.5 * (best[0] + mid[0]), 0.5 * (best[1] + mid[1])};
    auto along = [&](double t) {
      return P{c[0] + t * (worst[0] - c[0]), c[1] + t * (worst[1] - c[1])};
    };
    const P r = along(-1.0);
    const double fr = f(r);
    if (fr < v[o[0]]) {
      const P e = along(-2.0);
      const double fe = f(e);
      s[o[2]] = fe < fr ? e : r;
      v[o[2]] = std::min(fe, fr);
    } else if (fr < v[o[1]]) {
      s[o[2]] = r;
      v[o[2]] = fr;
    } else {
      const P k = fr < v[o[2]] ? along(-0.5) : along(0.5);
      const double fk = f(k);
      if (fk < std::min(fr, v[o[2]])) {
        s[o[2]] = k;
        v[o[2]] = fk;
      } else {  // shrink towards the best point
        for (int j : {o[1], o[2]}) {
          s[j] = P{0.5 * (s[j][0] + best[0]), 0.5 * (s[j][1] + best[1])};
          v[j] = f(s[j]);
        }
      }
    }
  }
  int b = 0;
  for (int k = 1; k < 3; ++k)
    if (v[k] < v[b]) b = k;
  return s[b];
}

// Vuong's test on the pointwise log-likelihoods of two models.
ModelComparison compare(const std::vector<double>& l1, const std::vector<double>& l2) {
  const double n = static_cast<double>(l1.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < l1.size(); ++k) sum += l1[k] - l2[k];
  const double mean = sum / n;
  double ss = 0.0;
  for (std::size_t k = 0; k < l1.size(); ++k) ss += (l1[k] - l2[k] - mean) * (l1[k] - l2[k] - mean);
  const double sd = std::sqrt(ss / n);
  ModelComparison c;
  if (!(sd > 0.0)) return c;
  c.ratio = sum / (std::sqrt(n) * sd);
  c.p_value = std::erfc(std::abs(c.ratio) / std::numbers::sqrt2);
  return c;
}

}  // namespace

double LengthFits::power_law_ccdf(double x) const {
  return x < x_min ? 1.0 : std::pow(x / x_min, 1.0 - power_law.alpha);
}

double LengthFits::lognormal_ccdf(double x) const {
  if (x < x_min) return 1.0;
  const double mass = 1.0 - lognormal_cdf(x_min, lognormal.mu, lognormal.sigma);
  return (1.0 - lognormal_cdf(x, lognormal.mu, lognormal.sigma)) / mass;
}

double LengthFits::exponential_ccdf(double x) const {
  return x < x_min ? 1.0 : std::exp(-exponential.lambda * (x - x_min));
}

std::optional<LengthFits> fit_lengths(const std::vector<double>& lengths,
                                      std::optional<double> x_min) {
  std::vector<double> data;
  for (double x : lengths)
    if (x > 0.0 && std::isfinite(x)) data.push_back(x);
  std::sort(data.begin(), data.end());
  if (data.size() < 3 || data.front() == data.back()) return std::nullopt;
  auto tail_of = [&](double m) {
    return std::vector<double>(std::lower_bound(data.begin(), data.end(), m), data.end());
  };
  auto power_d = [&](const std::vector<double>& tail, double m, double a) {
    return ks_distance(tail, [&](double x) { return 1.0 - std::pow(x / m, 1.0 - a); });
  };
  if (!x_min) {
    // Every distinct value but the largest, as powerlaw does.
    std::vector<double> candidates = data;
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    candidates.pop_back();
    double best_d = 1e300;
    for (double m : candidates) {
      const std::vector<double> tail = tail_of(m);
      if (tail.size() < 2) continue;
      const double d = power_d(tail, m, power_law_alpha(tail, m));
      if (d < best_d) {
        best_d = d;
        x_min = m;
      }
    }
  }
  if (!x_min || !(*x_min > 0.0)) return std::nullopt;
  const std::vector<double> tail = tail_of(*x_min);
  if (tail.size() < 3 || tail.front() == tail.back()) return std::nullopt;
  LengthFits f;
  f.count = data.size();
  f.tail = tail.size();
  f.x_min = *x_min;
  f.cut_fraction = 1.0 - static_cast<double>(tail.size()) / static_cast<double>(data.size());
  const double n = static_cast<double>(tail.size());
  const double m = *x_min;

  PowerLawFit& p = f.power_law;
  p.alpha = power_law_alpha(tail, m);
  p.sigma = (p.alpha - 1.0) / std::sqrt(n);
  p.ks_distance = power_d(tail, m, p.alpha);
  std::vector<double> lp, ll, le;
  for (double x : tail) lp.push_back(std::log((p.alpha - 1.0) / m) - p.alpha * std::log(x / m));

  double mean = 0.0;
  for (double x : tail) mean += x;
  mean /= n;
  ExponentialFit& e = f.exponential;
  e.lambda = mean > m ? 1.0 / (mean - m) : 0.0;
  for (double x : tail) le.push_back(std::log(e.lambda) - e.lambda * (x - m));
  e.ks_distance = ks_distance(tail, [&](double x) { return 1.0 - std::exp(-e.lambda * (x - m)); });

  double lm = 0.0, ls = 0.0;
  for (double x : tail) lm += std::log(x);
  lm /= n;
  for (double x : tail) ls += (std::log(x) - lm) * (std::log(x) - lm);
  ls = std::sqrt(ls / n);
  const auto negative_ll = [&](std::array<double, 2> q) {
    const double mu = q[0], sigma = std::exp(q[1]);
    double s = 0.0;
    for (double x : tail) s += lognormal_logpdf(x, mu, sigma, m);
    return std::isfinite(s) ? -s : 1e300;
  };
  const auto q = minimise(negative_ll, {lm, std::log(std::max(ls, 1e-3))}, 0.5);
  LognormalFit& g = f.lognormal;
  g.mu = q[0];
  g.sigma = std::exp(q[1]);
  for (double x : tail) ll.push_back(lognormal_logpdf(x, g.mu, g.sigma, m));
  const double mass = 1.0 - lognormal_cdf(m, g.mu, g.sigma);
  g.ks_distance = ks_distance(
      tail, [&](double x) { return (lognormal_cdf(x, g.mu, g.sigma) - (1.0 - mass)) / mass; });

  for (double v : lp) p.loglikelihood += v;
  for (double v : ll) g.loglikelihood += v;
  for (double v : le) e.loglikelihood += v;
  f.power_law_vs_lognormal = compare(lp, ll);
  f.power_law_vs_exponential = compare(lp, le);
  f.lognormal_vs_exponential = compare(ll, le);
  return f;
}

}  // namespace demdfn
