// Length and orientation distributions: validation, sampling, moments and CDFs.
#include "dfn/distributions.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "dfn/fracture.hpp"

namespace demdfn {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using LK = LengthDistribution::Kind;
using OK = OrientationDistribution::Kind;

bool finite_positive(double v) {
  return v > 0.0 && std::isfinite(v);
}

double normal_cdf(double z) {
  return 0.5 * std::erfc(-z / std::numbers::sqrt2);
}

void lognormal_params(double mean, double sd, double& mu, double& sigma) {
  const double s2 = std::log1p((sd * sd) / (mean * mean));
  sigma = std::sqrt(s2);
  mu = std::log(mean) - 0.5 * s2;
}

// Untruncated CDF of the exponential and log-normal kinds.
double raw_cdf(const LengthDistribution& d, double x) {
  if (x <= 0.0) return 0.0;
  if (d.kind == LK::exponential) return -std::expm1(-x / d.mean);
  double mu, sigma;
  lognormal_params(d.mean, d.sd, mu, sigma);
  if (sigma == 0.0) return x >= d.mean ? 1.0 : 0.0;
  return normal_cdf((std::log(x) - mu) / sigma);
}

double raw_pdf(const LengthDistribution& d, double x) {
  if (x <= 0.0) return 0.0;
  if (d.kind == LK::exponential) return std::exp(-x / d.mean) / d.mean;
  double mu, sigma;
  lognormal_params(d.mean, d.sd, mu, sigma);
  const double z = (std::log(x) - mu) / sigma;
  return std::exp(-0.5 * z * z) / (x * sigma * std::sqrt(2.0 * std::numbers::pi));
}

bool truncated(const LengthDistribution& d) {
  return d.min > 0.0 || d.max > 0.0;
}

double upper_limit(const LengthDistribution& d) {
  return d.max > 0.0 ? d.max : kInf;
}

// Probability mass kept by the truncation of an exponential / log-normal.
double kept_mass(const LengthDistribution& d) {
  const double hi = d.max > 0.0 ? raw_cdf(d, d.max) : 1.0;
  return hi - raw_cdf(d, d.min);
}

// k-th raw moment of a truncated exponential / log-normal by composite Simpson (in ln L for
// the log-normal, where the integrand is a smooth Gaussian bump).
double truncated_moment(const LengthDistribution& d, int k) {
  const int n = 20000;
  if (d.kind == LK::exponential) {
    const double a = d.min, b = d.max > 0.0 ? d.max : d.min + 60.0 * d.mean;
    const double h = (b - a) / n;
    double s = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double x = a + h * i;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      s += w * std::pow(x, k) * raw_pdf(d, x);
    }
    return s * h / 3.0 / kept_mass(d);
  }
  double mu, sigma;
  lognormal_params(d.mean, d.sd, mu, sigma);
  const double ua = d.min > 0.0 ? std::max(std::log(d.min), mu - 14.0 * sigma) : mu - 14.0 * sigma;
  const double ub = d.max > 0.0 ? std::min(std::log(d.max), mu + 14.0 * sigma) : mu + 14.0 * sigma;
  const double h = (ub - ua) / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double u = ua + h * i;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double z = (u - mu) / sigma;
    // density of ln L is the normal density; L^k = e^(k u)
    s += w * std::exp(k * u - 0.5 * z * z);
  }
  return s * h / 3.0 / (sigma * std::sqrt(2.0 * std::numbers::pi)) / kept_mass(d);
}

// k-th raw moment of the truncated power law.
double power_moment(const LengthDistribution& d, int k) {
  const double a = d.exponent, lo = d.min, hi = d.max;
  auto integral = [&](double p) {  // integral of L^p on [lo, hi]
    if (std::abs(p + 1.0) < 1e-12) return std::log(hi / lo);
    return (std::pow(hi, p + 1.0) - std::pow(lo, p + 1.0)) / (p + 1.0);
  };
  return integral(static_cast<double>(k) - a) / integral(-a);
}

}  // namespace

const char* to_string(LengthDistribution::Kind kind) {
  switch (kind) {
    case LK::constant:
      return "constant";
    case LK::uniform:
      return "uniform";
    case LK::exponential:
      return "exponential";
    case LK::lognormal:
      return "lognormal";
    case LK::power_law:
      return "power_law";
  }
  return "unknown";
}

LengthDistribution::Kind parse_length_kind(const std::string& name) {
  if (name == "constant") return LK::constant;
  if (name == "uniform") return LK::uniform;
  if (name == "exponential") return LK::exponential;
  if (name == "lognormal" || name == "log-normal" || name == "log_normal") return LK::lognormal;
  if (name == "power_law" || name == "power-law" || name == "powerlaw") return LK::power_law;
  throw Error(
      fmt::format("unknown length distribution '{}': expected one of constant, uniform, "
                  "exponential, lognormal, power_law",
                  name));
}

LengthDistribution LengthDistribution::constant(double v) {
  LengthDistribution d;
  d.kind = LK::constant;
  d.value = v;
  return d;
}
LengthDistribution LengthDistribution::uniform(double lo, double hi) {
  LengthDistribution d;
  d.kind = LK::uniform;
  d.min = lo;
  d.max = hi;
  return d;
}
LengthDistribution LengthDistribution::exponential(double m, double lo, double hi) {
  LengthDistribution d;
  d.kind = LK::exponential;
  d.mean = m;
  d.min = lo;
  d.max = hi;
  return d;
}
LengthDistribution LengthDistribution::lognormal(double m, double s, double lo, double hi) {
  LengthDistribution d;
  d.kind = LK::lognormal;
  d.mean = m;
  d.sd = s;
  d.min = lo;
  d.max = hi;
  return d;
}
LengthDistribution LengthDistribution::power_law(double a, double lo, double hi) {
  LengthDistribution d;
  d.kind = LK::power_law;
  d.exponent = a;
  d.min = lo;
  d.max = hi;
  return d;
}

void LengthDistribution::validate(const std::string& context) const {
  auto fail = [&](const std::string& what) {
    throw Error(fmt::format("{}: {} length distribution: {}", context, to_string(kind), what));
  };
  switch (kind) {
    case LK::constant:
      if (!finite_positive(value)) fail(fmt::format("value = {} must be > 0", value));
      break;
    case LK::uniform:
    case LK::power_law:
      if (!finite_positive(min)) fail(fmt::format("min = {} must be > 0", min));
      if (!(max >= min) || !std::isfinite(max))
        fail(fmt::format("max = {} must be finite and >= min = {}", max, min));
      if (kind == LK::power_law && !std::isfinite(exponent))
        fail("exponent must be a finite number");
      if (kind == LK::power_law && !(max > min)) fail("max must be > min");
      break;
    case LK::exponential:
    case LK::lognormal:
      if (!finite_positive(mean)) fail(fmt::format("mean = {} must be > 0", mean));
      // sd = 0 would be a constant length (distribution = "constant"), not a log-normal.
      if (kind == LK::lognormal && !(sd > 0.0 && std::isfinite(sd)))
        fail(fmt::format("sd = {} must be > 0", sd));
      if (!(min >= 0.0) || !std::isfinite(min)) fail(fmt::format("min = {} must be >= 0", min));
      if (max != 0.0 && !(max > min && std::isfinite(max)))
        fail(fmt::format("max = {} must be > min = {} (or 0 for no upper bound)", max, min));
      if (truncated(*this) && kept_mass(*this) < 1e-3)
        fail(fmt::format("truncation to [{}, {}] keeps only {:.3g} of the distribution; widen it",
                         min, max > 0.0 ? max : kInf, kept_mass(*this)));
      break;
  }
}

double LengthDistribution::sample(Rng& rng) const {
  switch (kind) {
    case LK::constant:
      return value;
    case LK::uniform:
      return rng.uniform(min, max);
    case LK::exponential: {
      // Inverse CDF of the exponential truncated to [min, max]: no rejection needed.
      const double span = upper_limit(*this) - min;
      const double keep = std::isfinite(span) ? -std::expm1(-span / mean) : 1.0;
      return min - mean * std::log1p(-rng.uniform() * keep);
    }
    case LK::lognormal: {
      double mu, sigma;
      lognormal_params(mean, sd, mu, sigma);
      const double hi = upper_limit(*this);
      for (int tries = 0; tries < 100000; ++tries) {
        const double x = std::exp(mu + sigma * rng.normal());
        if (x >= min && x <= hi) return x;
      }
      throw Error("log-normal length: truncation rejects nearly every sample");
    }
    case LK::power_law: {
      const double u = rng.uniform();
      const double a = exponent;
      if (std::abs(a - 1.0) < 1e-12) return min * std::pow(max / min, u);
      const double p = 1.0 - a;
      const double lo = std::pow(min, p), hi = std::pow(max, p);
      return std::clamp(std::pow(lo + u * (hi - lo), 1.0 / p), min, max);
    }
  }
  return value;
}

double LengthDistribution::expected() const {
  switch (kind) {
    case LK::constant:
      return value;
    case LK::uniform:
      return 0.5 * (min + max);
    case LK::exponential:
    case LK::lognormal:
      if (kind == LK::lognormal && sd == 0.0) return mean;
      return truncated(*this) ? truncated_moment(*this, 1) : mean;
    case LK::power_law:
      return power_moment(*this, 1);
  }
  return 0.0;
}

double LengthDistribution::variance() const {
  switch (kind) {
    case LK::constant:
      return 0.0;
    case LK::uniform:
      return (max - min) * (max - min) / 12.0;
    case LK::exponential:
    case LK::lognormal: {
      if (kind == LK::lognormal && sd == 0.0) return 0.0;
      if (!truncated(*this)) return kind == LK::exponential ? mean * mean : sd * sd;
      const double m1 = truncated_moment(*this, 1);
      return truncated_moment(*this, 2) - m1 * m1;
    }
    case LK::power_law: {
      const double m1 = power_moment(*this, 1);
      return power_moment(*this, 2) - m1 * m1;
    }
  }
  return 0.0;
}

double LengthDistribution::upper_bound() const {
  switch (kind) {
    case LK::constant:
      return value;
    case LK::uniform:
    case LK::power_law:
      return max;
    case LK::exponential:
      return upper_limit(*this);
    case LK::lognormal:
      return sd == 0.0 ? mean : upper_limit(*this);
  }
  return kInf;
}

double LengthDistribution::cdf(double x) const {
  switch (kind) {
    case LK::constant:
      return x >= value ? 1.0 : 0.0;
    case LK::uniform:
      if (max == min) return x >= min ? 1.0 : 0.0;
      return std::clamp((x - min) / (max - min), 0.0, 1.0);
    case LK::exponential:
    case LK::lognormal: {
      if (x < min) return 0.0;
      if (max > 0.0 && x >= max) return 1.0;
      return (raw_cdf(*this, x) - raw_cdf(*this, min)) / kept_mass(*this);
    }
    case LK::power_law: {
      if (x <= min) return 0.0;
      if (x >= max) return 1.0;
      const double a = exponent;
      if (std::abs(a - 1.0) < 1e-12) return std::log(x / min) / std::log(max / min);
      const double p = 1.0 - a;
      return (std::pow(x, p) - std::pow(min, p)) / (std::pow(max, p) - std::pow(min, p));
    }
  }
  return 0.0;
}

std::string LengthDistribution::describe() const {
  switch (kind) {
    case LK::constant:
      return fmt::format("constant {}", value);
    case LK::uniform:
      return fmt::format("uniform [{}, {}]", min, max);
    case LK::exponential:
      return fmt::format("exponential mean {} on [{}, {}]", mean, min, upper_limit(*this));
    case LK::lognormal:
      return fmt::format("lognormal mean {} sd {} on [{}, {}]", mean, sd, min, upper_limit(*this));
    case LK::power_law:
      return fmt::format("power law exponent {} on [{}, {}]", exponent, min, max);
  }
  return "?";
}

const char* to_string(OrientationDistribution::Kind kind) {
  switch (kind) {
    case OK::constant:
      return "constant";
    case OK::uniform:
      return "uniform";
    case OK::von_mises:
      return "von_mises";
  }
  return "unknown";
}

OrientationDistribution::Kind parse_orientation_kind(const std::string& name) {
  if (name == "constant") return OK::constant;
  if (name == "uniform") return OK::uniform;
  if (name == "von_mises" || name == "von-mises" || name == "vonmises") return OK::von_mises;
  throw Error(
      fmt::format("unknown orientation distribution '{}': expected one of constant, "
                  "uniform, von_mises",
                  name));
}

OrientationDistribution OrientationDistribution::constant(double dip) {
  OrientationDistribution d;
  d.kind = OK::constant;
  d.mean_deg = dip;
  return d;
}
OrientationDistribution OrientationDistribution::uniform(double lo, double hi) {
  OrientationDistribution d;
  d.kind = OK::uniform;
  d.min_deg = lo;
  d.max_deg = hi;
  return d;
}
OrientationDistribution OrientationDistribution::von_mises(double m, double k) {
  OrientationDistribution d;
  d.kind = OK::von_mises;
  d.mean_deg = m;
  d.kappa = k;
  return d;
}

void OrientationDistribution::validate(const std::string& context) const {
  auto fail = [&](const std::string& what) {
    throw Error(fmt::format("{}: {} orientation: {}", context, to_string(kind), what));
  };
  switch (kind) {
    case OK::constant:
      if (!std::isfinite(mean_deg)) fail("the dip angle must be a finite number of degrees");
      break;
    case OK::uniform:
      if (!std::isfinite(min_deg) || !std::isfinite(max_deg) || !(max_deg >= min_deg) ||
          max_deg - min_deg > 360.0)
        fail(fmt::format("range [{}, {}] degrees must satisfy min <= max <= min + 360", min_deg,
                         max_deg));
      break;
    case OK::von_mises:
      if (!std::isfinite(mean_deg)) fail("the mean must be a finite number of degrees");
      if (!(kappa >= 0.0) || !std::isfinite(kappa))
        fail(fmt::format("concentration kappa = {} must be >= 0 and finite", kappa));
      break;
  }
}

double sample_von_mises(Rng& rng, double kappa) {
  if (kappa < 1e-8) return rng.uniform(-std::numbers::pi, std::numbers::pi);
  if (kappa > 1e7) {  // Best-Fisher loses precision; the normal limit is exact to ~1/kappa
    const double v = rng.normal() / std::sqrt(kappa);
    return std::clamp(v, -std::numbers::pi, std::numbers::pi);
  }
  const double tau = 1.0 + std::sqrt(1.0 + 4.0 * kappa * kappa);
  const double rho = (tau - std::sqrt(2.0 * tau)) / (2.0 * kappa);
  const double r = (1.0 + rho * rho) / (2.0 * rho);
  double f;
  for (;;) {
    const double u1 = rng.uniform();
    const double u2 = rng.uniform_open0();
    const double z = std::cos(std::numbers::pi * u1);
    f = (1.0 + r * z) / (r + z);
    const double c = kappa * (r - f);
    if (c * (2.0 - c) - u2 > 0.0) break;
    if (std::log(c / u2) + 1.0 - c >= 0.0) break;
  }
  const double u3 = rng.uniform();
  const double theta = std::acos(std::clamp(f, -1.0, 1.0));
  return u3 < 0.5 ? -theta : theta;
}

double OrientationDistribution::sample_deg(Rng& rng) const {
  switch (kind) {
    case OK::constant:
      return axial_deg(mean_deg);
    case OK::uniform:
      return axial_deg(rng.uniform(min_deg, max_deg));
    case OK::von_mises:
      return axial_deg(mean_deg + sample_von_mises(rng, kappa) * 180.0 / std::numbers::pi);
  }
  return 0.0;
}

std::string OrientationDistribution::describe() const {
  switch (kind) {
    case OK::constant:
      return fmt::format("constant {} deg", mean_deg);
    case OK::uniform:
      return fmt::format("uniform [{}, {}] deg", min_deg, max_deg);
    case OK::von_mises:
      return fmt::format("von Mises mean {} deg kappa {}", mean_deg, kappa);
  }
  return "?";
}

}  // namespace demdfn
