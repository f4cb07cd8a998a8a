// Branch simplification and joining of branches through junctions (see trace_assembly.hpp).
#include "imaging/trace_assembly.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include "core/error.hpp"
#include "imaging/polyline_simplification.hpp"

namespace demdfn {

void validate(const TraceOptions& o) {
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance))
    throw Error(fmt::format("simplification tolerance {} px: expected a number >= 0", o.tolerance));
  if (!(o.join_angle_deg >= 0.0 && o.join_angle_deg <= 90.0))
    throw Error(fmt::format("join angle {} degrees: expected 0 to 90", o.join_angle_deg));
  if (!(o.direction_length > 0.0) || !std::isfinite(o.direction_length))
    throw Error(fmt::format("direction length {} px: expected a number > 0", o.direction_length));
}

namespace {

// One end of an edge: side 0 is points.front() (node a), side 1 is points.back() (node b).
struct EdgeEnd {
  int edge = -1;
  int side = 0;
  bool operator==(const EdgeEnd&) const = default;
};

// Unit direction leaving the node along the edge from `side`.
Vec2 leaving_direction(const std::vector<Vec2>& pts, int side, double length) {
  const std::size_t n = pts.size();
  auto at = [&](std::size_t k) { return side == 0 ? pts[k] : pts[n - 1 - k]; };
  const Vec2 origin = at(0);
  Vec2 far = at(n - 1);
  double run = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    run += norm(at(k) - at(k - 1));
    if (run >= length) {
      far = at(k);
      break;
    }
  }
  const Vec2 d = far - origin;
  const double l = norm(d);
  return l > 0.0 ? (1.0 / l) * d : Vec2{};
}

}  // namespace

std::vector<Trace> assemble_traces(const SkeletonGraph& g, const TraceOptions& o) {
  validate(o);
  const int ne = static_cast<int>(g.edges.size());
  std::vector<std::vector<Vec2>> simple(ne);
  for (int e = 0; e < ne; ++e)
    if (g.edges[e].alive) simple[e] = simplify_douglas_peucker(g.edges[e].points, o.tolerance);

  // partner[2 e + side]: the edge end this one continues into, if any.
  std::vector<EdgeEnd> partner(2 * static_cast<std::size_t>(ne), EdgeEnd{});
  if (o.join) {
    const double cos_limit = std::cos(o.join_angle_deg * std::numbers::pi / 180.0);
    for (int n = 0; n < static_cast<int>(g.nodes.size()); ++n) {
      const SkeletonNode& node = g.nodes[n];
      if (!node.alive || node.degree() < 3) continue;
      std::vector<EdgeEnd> ends;
      std::vector<Vec2> dirs;
      std::vector<int> seen;
      for (int e : node.edges) {
        const SkeletonEdge& edge = g.edges[e];
        const bool loop = edge.a == edge.b;
        const int count = static_cast<int>(std::count(seen.begin(), seen.end(), e));
        seen.push_back(e);
        const int side = loop ? count : (edge.a == n ? 0 : 1);
        ends.push_back({e, side});
        dirs.push_back(leaving_direction(edge.points, side, o.direction_length));
      }
      std::vector<std::tuple<double, int, int>> pairs;  // (-cos of deviation, i, j)
      for (std::size_t i = 0; i < ends.size(); ++i)
        for (std::size_t j = i + 1; j < ends.size(); ++j) {
          if (ends[i].edge == ends[j].edge) continue;  // a loop does not continue into itself
          const double c = -dot(dirs[i], dirs[j]);     // 1 for a straight continuation
          if (c >= cos_limit) pairs.emplace_back(-c, static_cast<int>(i), static_cast<int>(j));
        }
      std::sort(pairs.begin(), pairs.end());
      std::vector<char> used(ends.size(), 0);
      for (const auto& [c, i, j] : pairs) {
        if (used[i] || used[j]) continue;
        used[i] = used[j] = 1;
        partner[2 * ends[i].edge + ends[i].side] = ends[j];
        partner[2 * ends[j].edge + ends[j].side] = ends[i];
      }
    }
  }

  std::vector<char> taken(ne, 0);
  std::vector<Trace> traces;
  // Follows edges from `start` (entering its edge at start.side) until an unpaired end or
  // back at the start.
  auto walk = [&](EdgeEnd start) {
    Trace t;
    EdgeEnd cur = start;
    for (;;) {
      const int e = cur.edge;
      taken[e] = 1;
      t.edges.push_back(e);
      std::vector<Vec2> pts = simple[e];
      if (cur.side == 1) std::reverse(pts.begin(), pts.end());
      const SkeletonEdge& edge = g.edges[e];
      if (t.points.empty()) {
        t.first_node = cur.side == 0 ? edge.a : edge.b;
        t.points = pts;
      } else {
        t.points.insert(t.points.end(), pts.begin() + 1, pts.end());
      }
      t.last_node = cur.side == 0 ? edge.b : edge.a;
      const EdgeEnd next = partner[2 * e + (1 - cur.side)];
      if (next.edge < 0) break;
      if (next == start) {
        t.closed = true;
        break;
      }
      if (taken[next.edge]) break;  // cannot happen for a consistent pairing
      cur = next;
    }
    if (t.first_node == t.last_node && t.points.size() > 2 && t.points.front() == t.points.back())
      t.closed = true;
    traces.push_back(std::move(t));
  };
  for (int e = 0; e < ne; ++e) {
    if (!g.edges[e].alive || taken[e]) continue;
    for (int side = 0; side < 2; ++side)
      if (!taken[e] && partner[2 * e + side].edge < 0) walk({e, side});
  }
  for (int e = 0; e < ne; ++e)  // closed chains of paired ends
    if (g.edges[e].alive && !taken[e]) walk({e, 0});
  return traces;
}

}  // namespace demdfn
