// Thresholds (matrix value minus margin, Otsu, fixed) and the binarised map.
#include "inversion/binarise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace demdfn {

namespace {
std::vector<double> usable_values(const std::vector<double>& values,
                                  const std::vector<std::uint8_t>& usable) {
  if (values.size() != usable.size()) throw Error("binarise: values and mask differ in size");
  std::vector<double> v;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (usable[k] && std::isfinite(values[k])) v.push_back(values[k]);
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

std::optional<double> matrix_value(const std::vector<double>& values,
                                   const std::vector<std::uint8_t>& usable) {
  const std::vector<double> v = usable_values(values, usable);
  if (v.empty()) return std::nullopt;
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::optional<double> otsu_threshold(const std::vector<double>& values,
                                     const std::vector<std::uint8_t>& usable) {
  const std::vector<double> v = usable_values(values, usable);
  if (v.empty() || v.front() == v.back()) return std::nullopt;
  const double n = static_cast<double>(v.size());
  double total = 0.0;
  for (double x : v) total += x;
  double best = -1.0, best_t = 0.0, sum0 = 0.0;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    sum0 += v[k];
    if (v[k] == v[k + 1]) continue;
    const double n0 = static_cast<double>(k + 1), n1 = n - n0;
    const double m0 = sum0 / n0, m1 = (total - sum0) / n1;
    const double between = n0 * n1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      best_t = 0.5 * (v[k] + v[k + 1]);
    }
  }
  return best_t;
}

Binarisation binarise(const std::vector<double>& values, const std::vector<std::uint8_t>& usable,
                      const ThresholdOptions& options) {
  Binarisation b;
  b.matrix_value = matrix_value(values, usable).value_or(std::numeric_limits<double>::quiet_NaN());
  switch (options.method) {
    case ThresholdMethod::matrix_margin:
      b.threshold = b.matrix_value - options.margin;
      break;
    case ThresholdMethod::otsu:
      // A map with a single value has nothing below its matrix value.
      b.threshold =
          otsu_threshold(values, usable).value_or(-std::numeric_limits<double>::infinity());
      break;
    case ThresholdMethod::fixed:
      b.threshold = options.fixed;
      break;
  }
  b.cracked.assign(values.size(), 0);
  for (std::size_t k = 0; k < values.size(); ++k)
    if (usable[k] && std::isfinite(values[k]) && values[k] < b.threshold) {
      b.cracked[k] = 1;
      ++b.cracked_count;
    }
  return b;
}

}  // namespace demdfn
