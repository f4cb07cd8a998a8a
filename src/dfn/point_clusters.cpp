// Clusters by a sweep along x over the sorted points, joined with a union-find.
#include "dfn/point_clusters.hpp"

#include <algorithm>
#include <numeric>

namespace demdfn {

std::vector<std::size_t> cluster_points(const std::vector<Vec2>& pts, double tol) {
  std::vector<std::size_t> parent(pts.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  std::vector<std::size_t> order(pts.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return pts[a].x < pts[b].x ||
           (pts[a].x == pts[b].x && (pts[a].y < pts[b].y || (pts[a].y == pts[b].y && a < b)));
  });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && pts[order[j]].x - pts[order[i]].x <= tol; ++j) {
      const Vec2 a = pts[order[i]], b = pts[order[j]];
      const bool close = tol > 0.0 ? norm(a - b) <= tol : a == b;
      if (!close) continue;
      const std::size_t ra = find(order[i]), rb = find(order[j]);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  std::vector<std::size_t> out(pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) out[k] = find(k);
  return out;
}

}  // namespace demdfn
