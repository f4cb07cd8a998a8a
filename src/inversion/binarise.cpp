// Thresholds (matrix value minus margin, Otsu, fixed) and the binarised map.
#include "inversion/binarise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace demdfn {

namespace {
// The finite values of the usable windows, in map order.
std::vector<double> usable_values(const std::vector<double>& values,
                                  const std::vector<std::uint8_t>& usable) {
  if (values.size() != usable.size()) throw Error("binarise: values and mask differ in size");
  std::vector<double> v;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (usable[k] && std::isfinite(values[k])) v.push_back(values[k]);
  return v;
}
}  // namespace

std::optional<double> matrix_value(const std::vector<double>& values,
                                   const std::vector<std::uint8_t>& usable) {
  std::vector<double> v = usable_values(values, usable);
  if (v.empty()) return std::nullopt;
  // The median by selection (no full sort: every grid phase of a sweep takes one).
  const std::size_t n = v.size();
  const auto upper = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), upper, v.end());
  if (n % 2) return *upper;
  return 0.5 * (*std::max_element(v.begin(), upper) + *upper);
}

std::optional<double> otsu_threshold(const std::vector<double>& values,
                                     const std::vector<std::uint8_t>& usable) {
  std::vector<double> v = usable_values(values, usable);
  std::sort(v.begin(), v.end());
  const std::vector<double> ones(v.size(), 1.0);
  const auto split = otsu_split(v, ones);
  if (!split) return std::nullopt;
  return 0.5 * (v[*split] + v[*split + 1]);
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
    case ThresholdMethod::adaptive:
      throw Error("binarise: an adaptive threshold applies to images, not to coordination maps");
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
