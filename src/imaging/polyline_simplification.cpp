// Douglas-Peucker simplification (see polyline_simplification.hpp).
#include "imaging/polyline_simplification.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

#include "dfn/segment_geometry.hpp"

namespace demdfn {

namespace {

void simplify_range(const std::vector<Vec2>& p, std::size_t first, std::size_t last, double tol,
                    std::vector<char>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if (j <= i + 1) continue;
    double worst = -1.0;
    std::size_t at = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double d = point_segment_distance(p[k], p[i], p[j]);
      if (d > worst) {
        worst = d;
        at = k;
      }
    }
    if (worst > tol) {
      keep[at] = 1;
      stack.emplace_back(i, at);
      stack.emplace_back(at, j);
    }
  }
}

}  // namespace

std::vector<Vec2> simplify_douglas_peucker(const std::vector<Vec2>& points, double tolerance) {
  const std::size_t n = points.size();
  if (n <= 2) return points;
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  if (points.front() == points.back()) {
    std::size_t far = 0;
    double best = -1.0;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double d = norm(points[k] - points[0]);
      if (d > best) {
        best = d;
        far = k;
      }
    }
    keep[far] = 1;
    simplify_range(points, 0, far, tolerance, keep);
    simplify_range(points, far, n - 1, tolerance, keep);
  } else {
    simplify_range(points, 0, n - 1, tolerance, keep);
  }
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < n; ++k)
    if (keep[k]) out.push_back(points[k]);
  return out;
}

double max_deviation(const std::vector<Vec2>& points, const std::vector<Vec2>& simplified) {
  double worst = 0.0;
  for (const Vec2& p : points) {
    double d = simplified.size() == 1 ? norm(p - simplified[0]) : 1e300;
    for (std::size_t k = 1; k < simplified.size(); ++k)
      d = std::min(d, point_segment_distance(p, simplified[k - 1], simplified[k]));
    worst = std::max(worst, d);
  }
  return worst;
}

}  // namespace demdfn
