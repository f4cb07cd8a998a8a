// Tracing a skeleton into nodes and edges (see skeleton_graph.hpp).
#include "raster/skeleton_graph.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace demdfn {

double polyline_length(const std::vector<Vec2>& points) {
  double l = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) l += norm(points[k] - points[k - 1]);
  return l;
}

double SkeletonEdge::length() const {
  return polyline_length(points);
}

int SkeletonGraph::add_node(Vec2 position, int pixels) {
  SkeletonNode n;
  n.position = position;
  n.pixels = pixels;
  nodes.push_back(std::move(n));
  return static_cast<int>(nodes.size()) - 1;
}

int SkeletonGraph::add_edge(int a, int b, std::vector<Vec2> points) {
  SkeletonEdge e;
  e.a = a;
  e.b = b;
  e.points = std::move(points);
  edges.push_back(std::move(e));
  const int id = static_cast<int>(edges.size()) - 1;
  nodes[a].edges.push_back(id);
  nodes[b].edges.push_back(id);
  return id;
}

void SkeletonGraph::remove_edge(int e) {
  SkeletonEdge& edge = edges[e];
  if (!edge.alive) return;
  edge.alive = false;
  for (int end : {edge.a, edge.b}) {
    auto& list = nodes[end].edges;
    const auto it = std::find(list.begin(), list.end(), e);
    if (it != list.end()) list.erase(it);  // a loop is erased once per end
  }
}

std::size_t SkeletonGraph::live_nodes() const {
  return static_cast<std::size_t>(
      std::count_if(nodes.begin(), nodes.end(), [](const SkeletonNode& n) { return n.alive; }));
}

std::size_t SkeletonGraph::live_edges() const {
  return static_cast<std::size_t>(
      std::count_if(edges.begin(), edges.end(), [](const SkeletonEdge& e) { return e.alive; }));
}

double SkeletonGraph::total_length() const {
  double l = 0.0;
  for (const SkeletonEdge& e : edges)
    if (e.alive) l += e.length();
  return l;
}

std::map<int, std::size_t> SkeletonGraph::degree_histogram() const {
  std::map<int, std::size_t> h;
  for (const SkeletonNode& n : nodes)
    if (n.alive) ++h[n.degree()];
  return h;
}

namespace {

constexpr std::array<std::array<int, 2>, 8> kSteps = {
    {{1, 0}, {1, -1}, {0, -1}, {-1, -1}, {-1, 0}, {-1, 1}, {0, 1}, {1, 1}}};

}  // namespace

SkeletonGraph trace_skeleton(const Image8& skel) {
  SkeletonGraph g;
  const int w = skel.width, h = skel.height;
  const std::size_t n = skel.pixel_count();
  auto on = [&](int c, int r) { return skel.get(c, r) != 0; };
  auto centre = [](int c, int r) { return Vec2{c + 0.5, r + 0.5}; };
  std::vector<std::uint8_t> count(n, 0);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      if (!on(c, r)) continue;
      int k = 0;
      for (const auto& d : kSteps) k += on(c + d[0], r + d[1]);
      count[static_cast<std::size_t>(r) * w + c] = static_cast<std::uint8_t>(k);
    }
  std::vector<int> node_of(n, -1);
  std::vector<std::vector<std::pair<int, int>>> node_pixels;

  // Junction clusters, then ends, in raster order.
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      if (!on(c, r) || count[i] < 3 || node_of[i] >= 0) continue;
      std::vector<std::pair<int, int>> cluster{{c, r}};
      const int id = static_cast<int>(node_pixels.size());
      node_of[i] = id;
      for (std::size_t k = 0; k < cluster.size(); ++k) {
        const auto [cc, rr] = cluster[k];
        for (const auto& d : kSteps) {
          const int c2 = cc + d[0], r2 = rr + d[1];
          if (!on(c2, r2)) continue;
          const std::size_t j = static_cast<std::size_t>(r2) * w + c2;
          if (count[j] >= 3 && node_of[j] < 0) {
            node_of[j] = id;
            cluster.emplace_back(c2, r2);
          }
        }
      }
      Vec2 sum;
      for (const auto& [cc, rr] : cluster) sum = sum + centre(cc, rr);
      g.add_node((1.0 / static_cast<double>(cluster.size())) * sum,
                 static_cast<int>(cluster.size()));
      node_pixels.push_back(std::move(cluster));
    }
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      if (!on(c, r)) continue;
      if (count[i] == 0) ++g.isolated_pixels;
      if (count[i] != 1) continue;
      node_of[i] = static_cast<int>(node_pixels.size());
      g.add_node(centre(c, r));
      node_pixels.push_back({{c, r}});
    }

  std::vector<char> visited(n, 0);
  // Walks every path that leaves node k.
  auto trace_from = [&](int k) {
    const std::vector<std::pair<int, int>> own = node_pixels[k];  // node_pixels may grow
    for (const auto& [qc, qr] : own) {
      for (const auto& d : kSteps) {
        const int rc = qc + d[0], rr = qr + d[1];
        if (!on(rc, rr)) continue;
        const std::size_t ri = static_cast<std::size_t>(rr) * w + rc;
        const int m = node_of[ri];
        if (m == k) continue;
        if (m >= 0) {  // two nodes side by side
          if (k < m) g.add_edge(k, m, {g.nodes[k].position, g.nodes[m].position});
          continue;
        }
        if (visited[ri]) continue;
        std::vector<Vec2> pts{g.nodes[k].position};
        int pc = qc, pr = qr, cc = rc, cr = rr;
        for (;;) {
          visited[static_cast<std::size_t>(cr) * w + cc] = 1;
          pts.push_back(centre(cc, cr));
          int nc = -1, nr = -1;
          for (const auto& s : kSteps) {
            const int c2 = cc + s[0], r2 = cr + s[1];
            if ((c2 == pc && r2 == pr) || !on(c2, r2)) continue;
            const std::size_t j = static_cast<std::size_t>(r2) * w + c2;
            // Prefer a node, then an unvisited line pixel.
            if (node_of[j] >= 0) {
              nc = c2;
              nr = r2;
              break;
            }
            if (!visited[j] && nc < 0) {
              nc = c2;
              nr = r2;
            }
          }
          if (nc < 0) {  // dead end on a non-minimal skeleton: end the path with a node
            const int end = g.add_node(pts.back());
            node_pixels.push_back({});
            g.add_edge(k, end, std::move(pts));
            break;
          }
          const int stop = node_of[static_cast<std::size_t>(nr) * w + nc];
          if (stop >= 0) {
            pts.push_back(g.nodes[stop].position);
            if (stop != k || pts.size() > 4) g.add_edge(k, stop, std::move(pts));
            break;
          }
          pc = cc;
          pr = cr;
          cc = nc;
          cr = nr;
        }
      }
    }
  };
  for (int k = 0; k < static_cast<int>(node_pixels.size()); ++k) trace_from(k);

  // Closed loops without any node.
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      if (!on(c, r) || count[i] != 2 || visited[i] || node_of[i] >= 0) continue;
      const int k = static_cast<int>(node_pixels.size());
      node_of[i] = k;
      visited[i] = 1;
      g.add_node(centre(c, r));
      node_pixels.push_back({{c, r}});
      trace_from(k);
    }
  return g;
}

}  // namespace demdfn
