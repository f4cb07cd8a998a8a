// The rules of a window sweep's parameters, checked where they are given (the config's
// measure.window_ratios and measure.grid_phases, `demdfn invert --ratios/--phases`, `demdfn
// study --grid-phases`) and by the sweep itself (window_sweep.hpp).
#pragma once
#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <vector>

namespace demdfn {

// The most grid phases a sweep averages per window size.
inline constexpr std::uint64_t kMaxGridPhases = 4096;

// A sweep's window sizes must increase strictly (its error curve runs from the smallest
// window up: optimal_window.hpp): "" when they do, else the rule and the first size out of
// order, "expected strictly increasing window sizes (R_w/2R), got 0.5 after 0.9".
inline std::string window_ratio_order(const std::vector<double>& ratios) {
  for (std::size_t k = 1; k < ratios.size(); ++k)
    if (!(ratios[k] > ratios[k - 1]))
      return fmt::format("expected strictly increasing window sizes (R_w/2R), got {} after {}",
                         ratios[k], ratios[k - 1]);
  return {};
}

}  // namespace demdfn
