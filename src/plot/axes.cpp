#include "plot/axes.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace demdfn::plot {

namespace {

constexpr double kEps = 1e-9;  // relative slack for ticks landing on the range ends

// Digits after the decimal point needed to write multiples of `step` exactly.
int decimals_for(double step) {
  for (int d = 0; d < 16; ++d) {
    const double s = step * std::pow(10.0, d);
    if (std::abs(s - std::round(s)) <= 1e-6 * s) return d;
  }
  return 16;
}

std::string strip_minus_zero(std::string s) {
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace

Ticks nice_ticks(double lo, double hi, int max_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw Error(fmt::format("axis range [{}, {}] is not finite", lo, hi));
  if (hi < lo) std::swap(lo, hi);
  max_count = std::max(max_count, 2);
  Ticks t;
  const double span = hi - lo;
  const double mag = std::max(std::abs(lo), std::abs(hi));
  if (span <= mag * 1e-12 || span == 0.0) {
    t.values = {lo};
    t.step = mag > 0 ? std::pow(10.0, std::floor(std::log10(mag)) - 1) : 1.0;
    return t;
  }
  // Start one decade below the step that would give max_count intervals and walk up through
  // 1, 2, 5 x 10^k until the ticks inside [lo, hi] are few enough. Should that leave no tick at
  // all (a tiny max_count), the previous, finer step is kept.
  auto make = [&](double step) {
    Ticks r;
    r.step = step;
    const double first = std::ceil(lo / step - kEps);
    const double last = std::floor(hi / step + kEps);
    for (double i = first; i <= last; i += 1.0) {
      double v = i * step;
      if (std::abs(v) < step * kEps) v = 0.0;
      r.values.push_back(v);
    }
    return r;
  };
  double previous = 0.0;
  for (int k = static_cast<int>(std::floor(std::log10(span / max_count))) - 1;; ++k) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * std::pow(10.0, k);
      const double count = std::floor(hi / step + kEps) - std::ceil(lo / step - kEps) + 1;
      if (count > max_count) {
        previous = step;
        continue;
      }
      return make(count >= 1 || previous == 0.0 ? step : previous);
    }
  }
}

std::vector<std::string> tick_labels(const Ticks& ticks) {
  std::vector<std::string> out;
  double mag = 0.0;
  for (double v : ticks.values) mag = std::max(mag, std::abs(v));
  const bool scientific = mag >= 1e6 || (mag > 0 && ticks.step < 1e-4);
  if (!scientific) {
    const int d = decimals_for(ticks.step);
    for (double v : ticks.values) out.push_back(strip_minus_zero(fmt::format("{:.{}f}", v, d)));
    return out;
  }
  // One exponent for all: the largest magnitude's; mantissas with the decimals of the step.
  const int e = static_cast<int>(std::floor(std::log10(mag)));
  const double p = std::pow(10.0, e);
  const int d = decimals_for(ticks.step / p);
  for (double v : ticks.values) {
    if (v == 0.0) {
      out.emplace_back("0");
      continue;
    }
    out.push_back(strip_minus_zero(fmt::format("{:.{}f}e{}", v / p, d, e)));
  }
  return out;
}

std::string format_number(double value, int significant) {
  if (value == 0.0) return "0";
  return strip_minus_zero(fmt::format("{:.{}g}", value, std::clamp(significant, 1, 17)));
}

std::pair<double, double> axis_limits(const Axis& axis, double data_lo, double data_hi) {
  if (!(axis.scale > 0.0) || !std::isfinite(axis.scale))
    throw Error(
        fmt::format("axis '{}': scale must be a positive number, got {}", axis.label, axis.scale));
  if (!std::isfinite(data_lo) || !std::isfinite(data_hi) || data_hi < data_lo) {
    data_lo = 0.0;
    data_hi = 1.0;
  }
  double lo = data_lo, hi = data_hi;
  const double span = hi - lo;
  if (span > 0.0) {
    lo -= axis.padding * span;
    hi += axis.padding * span;
  } else {
    const double half = lo == 0.0 ? 1.0 : 0.1 * std::abs(lo);
    lo -= half;
    hi += half;
  }
  if (axis.min) lo = *axis.min;
  if (axis.max) hi = *axis.max;
  if (axis.min && !axis.max && hi <= lo) hi = lo + std::max(span, 1.0);
  if (axis.max && !axis.min && hi <= lo) lo = hi - std::max(span, 1.0);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    throw Error(
        fmt::format("axis '{}': limits [{}, {}] are empty or not finite", axis.label, lo, hi));
  return {lo, hi};
}

Ticks log_ticks(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi))
    throw Error(fmt::format("log axis range [{}, {}] is not finite", lo, hi));
  if (hi < lo) std::swap(lo, hi);
  Ticks t;
  t.step = 1.0;
  const int first = static_cast<int>(std::floor(lo - kEps)),
            last = static_cast<int>(std::ceil(hi + kEps));
  const bool fine = hi - lo < 2.0;
  for (int d = first; d <= last; ++d)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = d + std::log10(m);
      if (v >= lo - kEps && v <= hi + kEps) t.values.push_back(v);
    }
  if (t.values.empty()) t.values.push_back(lo);
  return t;
}

std::pair<double, double> log_axis_limits(const Axis& axis, double data_lo, double data_hi) {
  if (!(axis.scale > 0.0)) throw Error("axis scale must be positive");
  if ((axis.min && !(*axis.min > 0.0)) || (axis.max && !(*axis.max > 0.0)))
    throw Error(fmt::format("log axis '{}': fixed limits must be positive", axis.label));
  double lo = 1.0, hi = 10.0;
  if (std::isfinite(data_lo) && std::isfinite(data_hi) && data_lo > 0.0) {
    const double l0 = std::log10(data_lo), l1 = std::log10(data_hi);
    const double pad = l1 > l0 ? axis.padding * (l1 - l0) : 0.5;
    lo = std::pow(10.0, l0 - pad);
    hi = std::pow(10.0, l1 + pad);
  }
  if (axis.min) lo = *axis.min;
  if (axis.max) hi = *axis.max;
  if (!(hi > lo))
    throw Error(fmt::format("log axis '{}': limits [{}, {}] are empty", axis.label, lo, hi));
  return {lo, hi};
}

}  // namespace demdfn::plot
