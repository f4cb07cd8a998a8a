// Spur pruning, junction merging and pass-through nodes (see graph_cleanup.hpp).
#include "imaging/graph_cleanup.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace demdfn {

void validate(const GraphCleanupOptions& o) {
  if (!(o.spur >= 0.0) || !std::isfinite(o.spur))
    throw Error(fmt::format("spur length {} px: expected a number >= 0", o.spur));
  if (!std::isfinite(o.junction_merge))
    throw Error("junction merge distance: expected a finite number of pixels");
  if (!(o.junction_merge_factor >= 0.0) || !std::isfinite(o.junction_merge_factor))
    throw Error(
        fmt::format("junction merge factor {}: expected a number >= 0", o.junction_merge_factor));
  if (!(o.bridge_gap >= 0.0) || !std::isfinite(o.bridge_gap))
    throw Error(fmt::format("gap bridging {} px: expected a number >= 0", o.bridge_gap));
  if (!(o.bridge_angle_deg >= 0.0 && o.bridge_angle_deg <= 90.0))
    throw Error(fmt::format("gap bridging angle {} degrees: expected 0 to 90", o.bridge_angle_deg));
  if (!(o.direction_length > 0.0) || !std::isfinite(o.direction_length))
    throw Error(fmt::format("direction length {} px: expected a number > 0", o.direction_length));
}

std::size_t prune_spurs(SkeletonGraph& g, double max_length, GraphCleanupReport& report) {
  if (max_length <= 0.0) return 0;
  std::vector<std::pair<double, int>> candidates;
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const SkeletonEdge& edge = g.edges[e];
    if (!edge.alive || edge.a == edge.b) continue;
    const double l = edge.length();
    if (l < max_length) candidates.emplace_back(l, e);
  }
  std::sort(candidates.begin(), candidates.end());
  std::size_t removed = 0;
  for (const auto& [l, e] : candidates) {
    const SkeletonEdge& edge = g.edges[e];
    if (!edge.alive) continue;
    const int da = g.nodes[edge.a].degree(), db = g.nodes[edge.b].degree();
    int tip = -1;
    if (da == 1 && db >= 3) tip = edge.a;
    if (db == 1 && da >= 3) tip = edge.b;
    if (tip < 0) continue;
    g.remove_edge(e);
    g.nodes[tip].alive = false;
    ++removed;
    report.spur_length += l;
  }
  report.spurs_removed += removed;
  return removed;
}

namespace {

// Moves node n to p and the matching end point of each incident edge with it.
void move_node(SkeletonGraph& g, int n, Vec2 p) {
  g.nodes[n].position = p;
  for (int e : g.nodes[n].edges) {
    SkeletonEdge& edge = g.edges[e];
    if (edge.a == n) edge.points.front() = p;
    if (edge.b == n) edge.points.back() = p;
  }
}

}  // namespace

std::size_t merge_junctions(SkeletonGraph& g, const GraphCleanupOptions& o, const WidthAt& width_at,
                            GraphCleanupReport& report) {
  auto limit = [&](int a, int b) {
    if (o.junction_merge >= 0.0) return o.junction_merge;
    const double wa = width_at ? width_at(g.nodes[a].position) : 0.0;
    const double wb = width_at ? width_at(g.nodes[b].position) : 0.0;
    return std::max(2.0, o.junction_merge_factor * 0.5 * (wa + wb));
  };
  std::vector<std::pair<double, int>> candidates;
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    const SkeletonEdge& edge = g.edges[e];
    if (edge.alive && edge.a != edge.b) candidates.emplace_back(edge.length(), e);
  }
  std::sort(candidates.begin(), candidates.end());
  std::size_t merged = 0;
  for (const auto& [l0, e] : candidates) {
    SkeletonEdge& edge = g.edges[e];
    if (!edge.alive || edge.a == edge.b) continue;
    const int a = edge.a, b = edge.b;
    if (g.nodes[a].degree() < 3 || g.nodes[b].degree() < 3) continue;
    const double l = edge.length();  // may have changed with earlier merges
    if (l > limit(a, b)) continue;
    g.remove_edge(e);
    SkeletonNode& na = g.nodes[a];
    SkeletonNode& nb = g.nodes[b];
    const double wa = na.merged, wb = nb.merged;
    const Vec2 p = (1.0 / (wa + wb)) * (wa * na.position + wb * nb.position);
    // Re-attach b's edges to a.
    const std::vector<int> moved = nb.edges;
    for (int f : moved) {
      SkeletonEdge& fe = g.edges[f];
      if (fe.a == b) fe.a = a;
      if (fe.b == b) fe.b = a;
      g.nodes[a].edges.push_back(f);
    }
    g.nodes[b].edges.clear();
    g.nodes[b].alive = false;
    g.nodes[a].merged += g.nodes[b].merged;
    g.nodes[a].pixels += g.nodes[b].pixels;
    move_node(g, a, p);
    // A second a-b edge became a loop at a: keep it only if it is long enough to be real.
    for (int f : std::vector<int>(g.nodes[a].edges)) {
      const SkeletonEdge& fe = g.edges[f];
      if (fe.alive && fe.a == a && fe.b == a && fe.length() <= 2.0 * limit(a, a) + 2.0) {
        g.remove_edge(f);
        ++report.short_loops_removed;
      }
    }
    ++merged;
  }
  report.junctions_merged += merged;
  return merged;
}

std::size_t dissolve_pass_through_nodes(SkeletonGraph& g, GraphCleanupReport& report) {
  std::size_t dissolved = 0;
  for (int n = 0; n < static_cast<int>(g.nodes.size()); ++n) {
    SkeletonNode& node = g.nodes[n];
    if (!node.alive) continue;
    if (node.degree() == 0) {
      node.alive = false;
      continue;
    }
    if (node.degree() != 2 || node.edges[0] == node.edges[1]) continue;
    const int e1 = node.edges[0], e2 = node.edges[1];
    // Points of e1 ending at n, then e2 starting at n.
    std::vector<Vec2> p1 = g.edges[e1].points, p2 = g.edges[e2].points;
    const int u = g.other_end(e1, n), v = g.other_end(e2, n);
    if (g.edges[e1].b != n) std::reverse(p1.begin(), p1.end());
    if (g.edges[e2].a != n) std::reverse(p2.begin(), p2.end());
    p1.insert(p1.end(), p2.begin() + 1, p2.end());
    g.remove_edge(e1);
    g.remove_edge(e2);
    node.alive = false;
    g.add_edge(u, v, std::move(p1));
    ++dissolved;
  }
  report.nodes_dissolved += dissolved;
  return dissolved;
}

Vec2 arriving_direction(const SkeletonGraph& g, int e, int node, double length) {
  const std::vector<Vec2>& pts = g.edges[e].points;
  const bool at_end = g.edges[e].b == node;
  const std::size_t n = pts.size();
  auto at = [&](std::size_t k) { return at_end ? pts[n - 1 - k] : pts[k]; };  // from the node
  Vec2 far = at(n - 1);
  double run = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    run += norm(at(k) - at(k - 1));
    if (run >= length) {
      far = at(k);
      break;
    }
  }
  const Vec2 d = at(0) - far;
  const double l = norm(d);
  return l > 0.0 ? (1.0 / l) * d : Vec2{};
}

namespace {

// Connected components of the live graph (node -> component id).
std::vector<int> components(const SkeletonGraph& g) {
  std::vector<int> comp(g.nodes.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < g.nodes.size(); ++s) {
    if (!g.nodes[s].alive || comp[s] >= 0) continue;
    std::vector<int> stack{static_cast<int>(s)};
    comp[s] = next;
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      for (int e : g.nodes[n].edges) {
        const int m = g.other_end(e, n);
        if (comp[m] < 0) {
          comp[m] = next;
          stack.push_back(m);
        }
      }
    }
    ++next;
  }
  return comp;
}

}  // namespace

std::size_t bridge_gaps(SkeletonGraph& g, const GraphCleanupOptions& o,
                        GraphCleanupReport& report) {
  if (o.bridge_gap <= 0.0) return 0;
  const double cos_limit = std::cos(o.bridge_angle_deg * std::numbers::pi / 180.0);
  std::vector<int> ends;
  std::vector<Vec2> dirs;
  for (int n = 0; n < static_cast<int>(g.nodes.size()); ++n) {
    if (!g.nodes[n].alive || g.nodes[n].degree() != 1) continue;
    ends.push_back(n);
    dirs.push_back(arriving_direction(g, g.nodes[n].edges[0], n, o.direction_length));
  }
  // Ends binned in square cells of the gap's size: candidates lie in the 3 x 3 cells around.
  const double cell = o.bridge_gap;
  std::map<std::pair<long long, long long>, std::vector<int>> bins;
  auto key = [&](Vec2 p) {
    return std::pair<long long, long long>{static_cast<long long>(std::floor(p.x / cell)),
                                           static_cast<long long>(std::floor(p.y / cell))};
  };
  for (std::size_t i = 0; i < ends.size(); ++i)
    bins[key(g.nodes[ends[i]].position)].push_back(static_cast<int>(i));
  std::vector<std::tuple<double, int, int>> candidates;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const auto [kx, ky] = key(g.nodes[ends[i]].position);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = bins.find({kx + dx, ky + dy});
        if (it == bins.end()) continue;
        for (int j : it->second) {
          if (j <= static_cast<int>(i)) continue;
          const Vec2 gap = g.nodes[ends[j]].position - g.nodes[ends[i]].position;
          const double l = norm(gap);
          if (l > o.bridge_gap || l == 0.0) continue;
          const Vec2 u = (1.0 / l) * gap;
          if (dot(dirs[i], u) >= cos_limit && dot(dirs[j], -1.0 * u) >= cos_limit)
            candidates.emplace_back(l, static_cast<int>(i), j);
        }
      }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<int> comp = components(g);
  std::vector<char> used(ends.size(), 0);
  std::size_t bridged = 0;
  for (const auto& [l, i, j] : candidates) {
    if (used[i] || used[j]) continue;
    const int a = ends[i], b = ends[j];
    if (comp[a] == comp[b]) continue;
    used[i] = used[j] = 1;
    g.add_edge(a, b, {g.nodes[a].position, g.nodes[b].position});
    const int from = comp[b], to = comp[a];
    for (int& c : comp)
      if (c == from) c = to;
    ++bridged;
    report.bridge_length += l;
  }
  report.gaps_bridged += bridged;
  return bridged;
}

GraphCleanupReport cleanup_graph(SkeletonGraph& g, const GraphCleanupOptions& o,
                                 const WidthAt& width_at) {
  validate(o);
  GraphCleanupReport report;
  auto settle = [&] {
    for (int round = 0; round < 100; ++round) {
      std::size_t changes = prune_spurs(g, o.spur, report);
      changes += dissolve_pass_through_nodes(g, report);
      changes += merge_junctions(g, o, width_at, report);
      changes += dissolve_pass_through_nodes(g, report);
      if (changes == 0) break;
    }
  };
  settle();
  if (bridge_gaps(g, o, report) > 0) settle();
  return report;
}

}  // namespace demdfn
