// I/Y/X node classification with the segment index and the exact segment predicates.
#include "dfn/topology.hpp"

#include <algorithm>
#include <numeric>

#include "dfn/segment_geometry.hpp"
#include "dfn/segment_index.hpp"

namespace demdfn {
namespace {

bool close_to(Vec2 a, Vec2 b, double tol) {
  return tol > 0.0 ? norm(a - b) <= tol : (a.x == b.x && a.y == b.y);
}

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

const char* to_string(NodeType type) {
  switch (type) {
    case NodeType::I:
      return "I";
    case NodeType::Y:
      return "Y";
    case NodeType::X:
      return "X";
  }
  return "?";
}

Topology classify_nodes(const FractureSet& set, double tol, const Domain* area) {
  SegmentIndex index;
  index.build(set);
  Topology topo;
  std::vector<std::uint32_t> cand;
  const auto& fr = set.fractures;
  auto is_end = [&](std::uint32_t f, Vec2 p) {
    return !fr[f].points.empty() &&
           (close_to(p, fr[f].points.front(), tol) || close_to(p, fr[f].points.back(), tol));
  };

  // Ends: I when free, else candidates for Y nodes.
  struct End {
    Vec2 p;
    std::uint32_t fracture;
    std::int64_t touched;
  };
  std::vector<End> joined;
  for (std::uint32_t f = 0; f < fr.size(); ++f) {
    if (fr[f].points.size() < 2) continue;
    for (Vec2 e : {fr[f].points.front(), fr[f].points.back()}) {
      index.query(e, e, tol, cand);
      std::int64_t touched = -1;
      for (std::uint32_t k : cand) {
        if (index.fracture(k) == f) continue;
        if (segments_intersect(e, e, index.a(k), index.b(k), tol)) {
          touched = index.fracture(k);
          break;
        }
      }
      if (touched < 0) {
        if (!area || area->contains(e)) topo.nodes.push_back({NodeType::I, e, f, -1});
      } else {
        joined.push_back({e, f, touched});
      }
    }
  }
  // Merge coincident joined ends into single Y nodes (sweep in x).
  std::vector<std::size_t> order(joined.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return joined[a].p.x < joined[b].p.x ||
           (joined[a].p.x == joined[b].p.x && joined[a].p.y < joined[b].p.y);
  });
  UnionFind uf(joined.size());
  for (std::size_t a = 0; a < order.size(); ++a)
    for (std::size_t b = a + 1;
         b < order.size() && joined[order[b]].p.x - joined[order[a]].p.x <= tol; ++b)
      if (close_to(joined[order[a]].p, joined[order[b]].p, tol)) uf.unite(order[a], order[b]);
  for (std::size_t k = 0; k < joined.size(); ++k)
    if (uf.find(k) == k && (!area || area->contains(joined[k].p)))
      topo.nodes.push_back({NodeType::Y, joined[k].p, joined[k].fracture, joined[k].touched});

  // Crossings away from the ends of both fractures, deduplicated per fracture pair.
  struct Crossing {
    std::uint32_t a, b;
    Vec2 p;
  };
  std::vector<Crossing> crossings;
  for (std::size_t k = 0; k < index.size(); ++k) {
    const std::uint32_t fa = index.fracture(k);
    index.query(index.a(k), index.b(k), tol, cand);
    for (std::uint32_t m : cand) {
      const std::uint32_t fb = index.fracture(m);
      if (fb <= fa) continue;
      const SegmentIntersection s =
          intersect_segments(index.a(k), index.b(k), index.a(m), index.b(m), tol);
      if (!s.intersects()) continue;
      if (s.kind == IntersectionKind::overlap) {
        if (!is_end(fa, s.point) && !is_end(fb, s.point) && !is_end(fa, s.point2) &&
            !is_end(fb, s.point2))
          crossings.push_back({fa, fb, Vec2{1e300, 1e300}});  // marker: overlap
        continue;
      }
      if (is_end(fa, s.point) || is_end(fb, s.point)) continue;  // a Y (or I-with-tol) case
      crossings.push_back({fa, fb, s.point});
    }
  }
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& x, const Crossing& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    return x.p.x < y.p.x || (x.p.x == y.p.x && x.p.y < y.p.y);
  });
  for (std::size_t k = 0; k < crossings.size(); ++k) {
    const Crossing& c = crossings[k];
    if (c.p.x == 1e300) {
      if (k == 0 || crossings[k - 1].a != c.a || crossings[k - 1].b != c.b ||
          crossings[k - 1].p.x != 1e300)
        ++topo.overlaps;
      continue;
    }
    bool dup = false;
    for (std::size_t j = k; j-- > 0;) {
      const Crossing& d = crossings[j];
      if (d.a != c.a || d.b != c.b) break;
      if (d.p.x != 1e300 && close_to(d.p, c.p, tol)) {
        dup = true;
        break;
      }
    }
    if (dup) continue;
    if (!area || area->contains(c.p))
      topo.nodes.push_back({NodeType::X, c.p, c.a, static_cast<std::int64_t>(c.b)});
  }
  for (const auto& n : topo.nodes) {
    if (n.type == NodeType::I)
      ++topo.i_nodes;
    else if (n.type == NodeType::Y)
      ++topo.y_nodes;
    else
      ++topo.x_nodes;
  }
  const double ni = static_cast<double>(topo.i_nodes), ny = static_cast<double>(topo.y_nodes),
               nx = static_cast<double>(topo.x_nodes);
  if (ni + ny > 0.0) topo.connections_per_line = 4.0 * (ny + nx) / (ni + ny);
  topo.branches = 0.5 * (ni + 3.0 * ny + 4.0 * nx);
  if (topo.branches > 0.0) topo.connections_per_branch = (3.0 * ny + 4.0 * nx) / topo.branches;
  return topo;
}

}  // namespace demdfn
