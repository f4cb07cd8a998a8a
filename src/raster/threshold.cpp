#include "raster/threshold.hpp"

#include "core/error.hpp"

namespace demdfn {

const char* to_string(ThresholdMethod method) {
  switch (method) {
    case ThresholdMethod::fixed:
      return "fixed";
    case ThresholdMethod::otsu:
      return "otsu";
    case ThresholdMethod::adaptive:
      return "adaptive";
    case ThresholdMethod::matrix_margin:
      return "matrix";
  }
  return "?";
}

std::optional<std::size_t> otsu_split(std::span<const double> values,
                                      std::span<const double> weights) {
  if (values.size() != weights.size()) throw Error("otsu: values and weights differ in size");
  double n = 0.0, total = 0.0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    n += weights[k];
    total += values[k] * weights[k];
  }
  std::optional<std::size_t> split;
  double w0 = 0.0, sum0 = 0.0, best = -1.0;
  for (std::size_t k = 0; k + 1 < values.size(); ++k) {
    w0 += weights[k];
    sum0 += values[k] * weights[k];
    if (values[k] == values[k + 1]) continue;
    const double w1 = n - w0;
    if (w0 == 0.0 || w1 == 0.0) continue;
    const double m0 = sum0 / w0, m1 = (total - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      split = k;
    }
  }
  return split;
}

}  // namespace demdfn
