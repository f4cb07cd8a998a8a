// Binarisation of a coordination map (SPEC section 6): a window is "cracked" when its value
// is strictly below a threshold. Default threshold: the intact matrix value minus a margin,
//   matrix value = median of the usable windows' values (the map's dominant value: 6 for
//                  a hexagonal packing, 4 for a square one, since uncracked windows are the
//                  majority of any map worth inverting),
//   threshold    = matrix value - margin, margin = 0.25 coordination units by default
//                  (one removed link shared by two members lowers a window of N members by
//                  2/N, so 0.25 ignores single links in windows of more than 8 members).
// Alternatives: Otsu's threshold over the usable values (between-class variance maximised
// over the midpoints between distinct values), or a fixed threshold.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "raster/threshold.hpp"

namespace demdfn {

struct ThresholdOptions {
  ThresholdMethod method = ThresholdMethod::matrix_margin;
  double margin = 0.25;  // matrix_margin
  double fixed = 0.0;    // fixed
};

struct Binarisation {
  double matrix_value = 0.0;  // median of the usable values (NaN when none)
  double threshold = 0.0;
  std::vector<std::uint8_t> cracked;  // per window, 0 for unusable windows
  std::size_t cracked_count = 0;
};

// Median of values[k] over usable[k] != 0 and finite; nullopt when none.
std::optional<double> matrix_value(const std::vector<double>& values,
                                   const std::vector<std::uint8_t>& usable);
// Otsu's threshold of the usable values; nullopt when fewer than two distinct values.
std::optional<double> otsu_threshold(const std::vector<double>& values,
                                     const std::vector<std::uint8_t>& usable);

Binarisation binarise(const std::vector<double>& values, const std::vector<std::uint8_t>& usable,
                      const ThresholdOptions& options = {});

}  // namespace demdfn
