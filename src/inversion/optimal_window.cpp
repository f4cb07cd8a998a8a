// Optimal-window criteria: tolerance on the smallest-window error, and the knee.
#include "inversion/optimal_window.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace demdfn {

OptimalWindow select_optimal_window(const std::vector<double>& x, const std::vector<double>& e,
                                    double tolerance) {
  if (x.empty() || x.size() != e.size())
    throw Error("optimal window: need equally long, non-empty x and error lists");
  for (std::size_t k = 1; k < x.size(); ++k)
    if (!(x[k] > x[k - 1])) throw Error("optimal window: window sizes must increase");
  OptimalWindow o;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) o.first_differences.push_back(e[k + 1] - e[k]);
  const std::size_t n = x.size();
  o.tolerance_index = 0;
  if (std::isfinite(e[0]))
    for (std::size_t k = 1; k < n && std::isfinite(e[k]) && e[k] <= e[0] + tolerance; ++k)
      o.tolerance_index = k;

  std::vector<std::size_t> pts;
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(e[k])) pts.push_back(k);
  o.knee_index = pts.empty() ? n - 1 : pts.back();
  if (pts.size() >= 3) {
    const std::size_t a = pts.front(), b = pts.back();
    double e_lo = e[a];
    for (std::size_t k : pts) e_lo = std::min(e_lo, e[k]);
    double e_hi = e_lo;
    for (std::size_t k : pts) e_hi = std::max(e_hi, e[k]);
    if (e[b] > e[a] && e_hi > e_lo) {
      const double xs = x[b] - x[a], es = e_hi - e_lo;
      const double ya = (e[a] - e_lo) / es, yb = (e[b] - e_lo) / es;
      double best = 0.0;
      for (std::size_t k : pts) {
        const double t = (x[k] - x[a]) / xs;
        const double below = (ya + t * (yb - ya)) - (e[k] - e_lo) / es;
        if (below > best + 1e-12) {
          best = below;
          o.knee_index = k;
        }
      }
    }
  }
  return o;
}

}  // namespace demdfn
