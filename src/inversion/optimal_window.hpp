// Optimal window on an error curve e(x), x = R_w/2R increasing (SPEC section 6).
//   first differences  d_k = e_{k+1} - e_k (k = 0 .. n-2), the paper's first-order
//                      differences taken from the starting point;
//   tolerance          the largest x_k such that every e_j, j <= k, stays within
//                      e_0 + tolerance (e_0: the smallest window's error; default
//                      tolerance kDefaultWindowTolerance, five percentage points of
//                      relative error);
//   knee               with x and e scaled to [0, 1] over the curve, the point farthest
//                      below the chord from the first to the last point (Kneedle, for a
//                      curve that is flat and then rises); when no point lies below the
//                      chord (a straight or concave curve) or the curve does not rise
//                      (e_last <= e_0), the knee is the last point: larger windows cost
//                      nothing in accuracy there.
// Non-finite errors end the curve for the tolerance criterion and are skipped by the knee.
#pragma once
#include <cstddef>
#include <vector>

namespace demdfn {

// The tolerance criterion's default (the sweep's and a run's [measure] tolerance).
inline constexpr double kDefaultWindowTolerance = 0.05;

enum class WindowCriterion { tolerance, knee };

struct OptimalWindow {
  std::vector<double> first_differences;
  std::size_t tolerance_index = 0;
  std::size_t knee_index = 0;
  std::size_t index(WindowCriterion c) const {
    return c == WindowCriterion::tolerance ? tolerance_index : knee_index;
  }
};

// Throws demdfn::Error for empty or unequal inputs or x not strictly increasing.
OptimalWindow select_optimal_window(const std::vector<double>& x, const std::vector<double>& e,
                                    double tolerance = kDefaultWindowTolerance);

}  // namespace demdfn
