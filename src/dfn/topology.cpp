// Nodes and branches of a trace network (see topology.hpp for the rules). The steps:
//   1. the network's traces: cut to the area, short ones dropped, optionally chained;
//   2. exact meetings of every two traces (segment index + exact predicates);
//   3. each end: E, free, touching another trace (snapped), or an overshoot cut back;
//   4. stops along each trace (its ends and every meeting), node points clustered;
//   5. pieces between consecutive stops, degrees, node classes, branches through V nodes.
#include "dfn/topology.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "core/error.hpp"
#include "dfn/clip.hpp"
#include "dfn/point_clusters.hpp"
#include "dfn/segment_geometry.hpp"
#include "dfn/segment_index.hpp"
#include "dfn/trace_chaining.hpp"

namespace demdfn {

namespace {

// A place on a trace: arc length from its start.
struct Stop {
  double arc = 0.0;
  Vec2 point;  // where the trace is cut there (on it, or its snapped end)
  std::size_t node_point = 0;
};

// An exact meeting of two different traces away from both traces' ends.
struct Meeting {
  std::uint32_t a, b;  // traces, a < b
  double arc_a, arc_b;
  Vec2 point;
};

struct NearestPoint {
  std::uint32_t trace = 0;
  double distance = 0.0;
  double arc = 0.0;  // on that trace
  Vec2 point;
};

class Network {
 public:
  Network(const FractureSet& traces, double tol, const std::optional<Domain>& area)
      : set_(traces), tol_(tol), area_(area) {
    // Points cut at the boundary lie on it up to the rounding of the cut.
    if (area_) {
      const Box b = area_->bounds();
      boundary_tol_ = std::max(tol_, 1e-12 * std::hypot(b.width(), b.height()));
    }
    index_.build(set_);
    arcs_.resize(set_.size());
    for (std::size_t f = 0; f < set_.size(); ++f) {
      const auto& p = set_.fractures[f].points;
      arcs_[f].assign(p.size(), 0.0);
      for (std::size_t k = 1; k < p.size(); ++k)
        arcs_[f][k] = arcs_[f][k - 1] + norm(p[k] - p[k - 1]);
    }
  }

  Topology build();

 private:
  double arc_at(std::uint32_t f, std::uint32_t seg, Vec2 p) const {
    const auto& pts = set_.fractures[f].points;
    return arcs_[f][seg] + norm(p - pts[seg]);
  }
  double length(std::uint32_t f) const { return arcs_[f].back(); }
  bool is_trace_end(std::uint32_t f, Vec2 p) const {
    const auto& pts = set_.fractures[f].points;
    return p == pts.front() || p == pts.back();
  }
  void find_meetings();
  std::optional<NearestPoint> nearest_other_trace(std::uint32_t f, Vec2 e) const;
  double distance_to_trace(Vec2 p, std::uint32_t g) const;
  bool tail_near(std::uint32_t f, double arc_from, double arc_to, Vec2 end, std::uint32_t g) const;
  std::size_t add_point(Vec2 p) {
    node_points_.push_back(p);
    return node_points_.size() - 1;
  }
  void resolve_ends();
  void build_graph(Topology& topo);

  const FractureSet& set_;
  double tol_;
  double boundary_tol_ = 0.0;
  const std::optional<Domain>& area_;
  SegmentIndex index_;
  std::vector<std::vector<double>> arcs_;  // per trace, arc length at each vertex
  std::vector<Meeting> meetings_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> meetings_of_pair_;
  std::size_t overlaps_ = 0;
  std::vector<Vec2> node_points_;
  std::vector<std::vector<Stop>> stops_;       // per trace
  std::vector<std::array<double, 2>> extent_;  // per trace, the arcs kept (trims)
  std::size_t snapped_ = 0, trimmed_ = 0;
};

void Network::find_meetings() {
  std::vector<std::uint32_t> cand;
  std::map<std::pair<std::uint32_t, std::uint32_t>, bool> overlapping;
  for (std::size_t k = 0; k < index_.size(); ++k) {
    const std::uint32_t fa = index_.fracture(k);
    index_.query(index_.a(k), index_.b(k), 0.0, cand);
    for (std::uint32_t m : cand) {
      const std::uint32_t fb = index_.fracture(m);
      if (fb <= fa) continue;
      const SegmentIntersection s =
          intersect_segments(index_.a(k), index_.b(k), index_.a(m), index_.b(m));
      if (!s.intersects()) continue;
      if (s.kind == IntersectionKind::overlap) {
        overlapping[{fa, fb}] = true;
        continue;
      }
      // Ends lying on another trace are found from the ends (resolve_ends).
      if (is_trace_end(fa, s.point) || is_trace_end(fb, s.point)) continue;
      const Meeting mt{fa, fb, arc_at(fa, index_.segment(k), s.point),
                       arc_at(fb, index_.segment(m), s.point), s.point};
      meetings_of_pair_[{fa, fb}].push_back(meetings_.size());
      meetings_.push_back(mt);
    }
  }
  overlaps_ = overlapping.size();
}

std::optional<NearestPoint> Network::nearest_other_trace(std::uint32_t f, Vec2 e) const {
  std::vector<std::uint32_t> cand;
  index_.query(e, e, tol_, cand);
  std::optional<NearestPoint> best;
  for (std::uint32_t k : cand) {
    const std::uint32_t g = index_.fracture(k);
    if (g == f) continue;
    const Vec2 a = index_.a(k), b = index_.b(k);
    // The exact test decides touching at tol = 0 (and exact contacts at any tol).
    const bool on = segments_intersect(e, e, a, b, 0.0);
    const double d = on ? 0.0 : point_segment_distance(e, a, b);
    if (!on && !(d <= tol_)) continue;
    if (best && !(d < best->distance)) continue;
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = on || len2 == 0.0 ? -1.0 : std::clamp(dot(e - a, ab) / len2, 0.0, 1.0);
    const Vec2 q = on ? e : (t <= 0.0 ? a : (t >= 1.0 ? b : a + t * ab));
    best = NearestPoint{g, d, arc_at(g, index_.segment(k), q), q};
  }
  return best;
}

double Network::distance_to_trace(Vec2 p, std::uint32_t g) const {
  std::vector<std::uint32_t> cand;
  index_.query(p, p, tol_, cand);
  double d = 1e300;
  for (std::uint32_t k : cand)
    if (index_.fracture(k) == g)
      d = std::min(d, point_segment_distance(p, index_.a(k), index_.b(k)));
  return d;
}

// True when f's vertices strictly between the arcs, and its end, lie within tol of g.
bool Network::tail_near(std::uint32_t f, double arc_from, double arc_to, Vec2 end,
                        std::uint32_t g) const {
  if (!(distance_to_trace(end, g) <= tol_)) return false;
  const auto& pts = set_.fractures[f].points;
  const double lo = std::min(arc_from, arc_to), hi = std::max(arc_from, arc_to);
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (arcs_[f][k] > lo && arcs_[f][k] < hi && !(distance_to_trace(pts[k], g) <= tol_))
      return false;
  return true;
}

void Network::resolve_ends() {
  const std::size_t n = set_.size();
  stops_.assign(n, {});
  extent_.assign(n, {0.0, 0.0});
  for (std::size_t f = 0; f < n; ++f) extent_[f] = {0.0, length(static_cast<std::uint32_t>(f))};
  // Meetings first: a node of several points is represented by a meeting point.
  std::vector<std::size_t> meeting_point(meetings_.size());
  for (std::size_t m = 0; m < meetings_.size(); ++m)
    meeting_point[m] = add_point(meetings_[m].point);

  struct EndStop {
    std::uint32_t trace;
    Stop stop;
  };
  std::vector<EndStop> abutments;  // stops on the touched traces
  for (std::uint32_t f = 0; f < n; ++f) {
    const auto& pts = set_.fractures[f].points;
    for (int side = 0; side < 2; ++side) {
      const Vec2 e = side == 0 ? pts.front() : pts.back();
      const double arc_e = side == 0 ? 0.0 : length(f);
      if (area_ && area_->boundary_distance(e) <= boundary_tol_) {
        stops_[f].push_back({arc_e, e, add_point(e)});
        continue;
      }
      const std::optional<NearestPoint> near = nearest_other_trace(f, e);
      if (!near) {
        stops_[f].push_back({arc_e, e, add_point(e)});
        continue;
      }
      const std::uint32_t g = near->trace;
      if (near->distance > 0.0) {
        // Past a crossing with g on a tail that stays near g: cut back to the crossing.
        const auto it = meetings_of_pair_.find({std::min(f, g), std::max(f, g)});
        std::ptrdiff_t best = -1;
        double best_gap = 1e300;
        if (it != meetings_of_pair_.end())
          for (std::size_t m : it->second) {
            const double arc_c = meetings_[m].a == f ? meetings_[m].arc_a : meetings_[m].arc_b;
            const double gap = std::abs(arc_c - arc_e);
            if (gap < best_gap) {
              best_gap = gap;
              best = static_cast<std::ptrdiff_t>(m);
            }
          }
        if (best >= 0 && best_gap <= 0.5 * length(f)) {
          const Meeting& mt = meetings_[static_cast<std::size_t>(best)];
          const double arc_c = mt.a == f ? mt.arc_a : mt.arc_b;
          if (tail_near(f, arc_c, arc_e, e, g)) {
            if (side == 0)
              extent_[f][0] = std::max(extent_[f][0], arc_c);
            else
              extent_[f][1] = std::min(extent_[f][1], arc_c);
            ++trimmed_;
            continue;  // the meeting's own stops make the node
          }
        }
        ++snapped_;
      }
      const std::size_t p = add_point(near->point);
      stops_[f].push_back({arc_e, near->point, p});
      abutments.push_back({g, {near->arc, near->point, p}});
    }
  }
  for (const auto& a : abutments) stops_[a.trace].push_back(a.stop);
  // Meetings on the cut tails are gone; the ones where a tail was cut keep their stops, which
  // are now that trace's end.
  for (std::size_t m = 0; m < meetings_.size(); ++m) {
    const Meeting& mt = meetings_[m];
    auto kept = [&](std::uint32_t f, double arc) {
      return arc >= extent_[f][0] && arc <= extent_[f][1];
    };
    if (!kept(mt.a, mt.arc_a) || !kept(mt.b, mt.arc_b)) continue;
    stops_[mt.a].push_back({mt.arc_a, mt.point, meeting_point[m]});
    stops_[mt.b].push_back({mt.arc_b, mt.point, meeting_point[m]});
  }
  // Abutments onto a cut tail now meet nothing there: drop them with the tail.
  for (std::size_t f = 0; f < n; ++f) {
    auto& s = stops_[f];
    s.erase(std::remove_if(
                s.begin(), s.end(),
                [&](const Stop& st) { return st.arc < extent_[f][0] || st.arc > extent_[f][1]; }),
            s.end());
  }
}

struct Piece {
  std::vector<Vec2> points;
  std::uint32_t trace;
  std::size_t node0, node1;  // cluster roots
};

// The trace's vertices strictly between two arcs, in order.
void interior_vertices(const std::vector<Vec2>& pts, const std::vector<double>& arcs, double lo,
                       double hi, std::vector<Vec2>& out) {
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (arcs[k] > lo && arcs[k] < hi) out.push_back(pts[k]);
}

NodeType node_class(std::uint32_t degree, bool boundary) {
  if (boundary) return NodeType::E;
  if (degree <= 1) return NodeType::I;
  if (degree == 2) return NodeType::V;
  return degree == 3 ? NodeType::Y : NodeType::X;
}

char end_class(NodeType t) {
  return t == NodeType::I ? 'I' : (t == NodeType::E ? 'E' : 'C');
}

BranchType branch_class(NodeType a, NodeType b) {
  char x = end_class(a), y = end_class(b);
  if (x > y) std::swap(x, y);  // order C < E < I
  if (x == 'C') return y == 'C' ? BranchType::CC : (y == 'E' ? BranchType::CE : BranchType::CI);
  if (x == 'E') return y == 'E' ? BranchType::EE : BranchType::IE;
  return BranchType::II;
}

void Network::build_graph(Topology& topo) {
  const std::vector<std::size_t> root = cluster_points(node_points_, tol_);
  // Pieces between consecutive stops of every trace.
  std::vector<Piece> pieces;
  for (std::uint32_t f = 0; f < set_.size(); ++f) {
    auto s = stops_[f];
    std::sort(s.begin(), s.end(), [&](const Stop& x, const Stop& y) {
      return x.arc < y.arc || (x.arc == y.arc && root[x.node_point] < root[y.node_point]);
    });
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
      const std::size_t n0 = root[s[k].node_point], n1 = root[s[k + 1].node_point];
      if (n0 == n1) continue;
      Piece p{{s[k].point}, f, n0, n1};
      interior_vertices(set_.fractures[f].points, arcs_[f], s[k].arc, s[k + 1].arc, p.points);
      p.points.push_back(s[k + 1].point);
      pieces.push_back(std::move(p));
    }
  }
  // Nodes: every cluster with a piece end, numbered in the order of their roots.
  std::map<std::size_t, std::uint32_t> node_of_root;
  for (const Piece& p : pieces)
    for (std::size_t r : {p.node0, p.node1}) node_of_root.emplace(r, 0);
  // A trace with no stop left (every end on a meeting that clustered away) has no node.
  std::uint32_t next = 0;
  for (auto& [r, id] : node_of_root) {
    id = next++;
    TopologyNode node;
    node.position = node_points_[r];
    topo.nodes.push_back(node);
  }
  std::vector<std::vector<std::pair<std::size_t, int>>> at_node(topo.nodes.size());
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    Piece& p = pieces[k];
    const std::uint32_t a = node_of_root[p.node0], b = node_of_root[p.node1];
    p.points.front() = topo.nodes[a].position;
    p.points.back() = topo.nodes[b].position;
    at_node[a].push_back({k, 0});
    at_node[b].push_back({k, 1});
    for (std::uint32_t n : {a, b}) topo.nodes[n].traces.push_back(p.trace);
  }
  for (std::size_t n = 0; n < topo.nodes.size(); ++n) {
    TopologyNode& node = topo.nodes[n];
    node.degree = static_cast<std::uint32_t>(at_node[n].size());
    std::sort(node.traces.begin(), node.traces.end());
    node.traces.erase(std::unique(node.traces.begin(), node.traces.end()), node.traces.end());
    const bool boundary = area_ && area_->boundary_distance(node.position) <= boundary_tol_;
    node.type = node_class(node.degree, boundary);
  }
  // Branches: pieces joined through V nodes, walked from every other node, then the cycles.
  std::vector<bool> used(pieces.size(), false);
  auto walk = [&](std::size_t piece, int from_end) {
    TopologyBranch br;
    br.trace = pieces[piece].trace;
    std::uint32_t start = node_of_root[from_end == 0 ? pieces[piece].node0 : pieces[piece].node1];
    br.node0 = start;
    std::size_t cur = piece;
    int entry = from_end;
    while (true) {
      used[cur] = true;
      std::vector<Vec2> pts = pieces[cur].points;
      if (entry == 1) std::reverse(pts.begin(), pts.end());
      br.points.insert(br.points.end(), pts.begin() + (br.points.empty() ? 0 : 1), pts.end());
      const std::uint32_t end = node_of_root[entry == 0 ? pieces[cur].node1 : pieces[cur].node0];
      br.node1 = end;
      if (topo.nodes[end].type != NodeType::V || end == start) break;
      std::size_t nxt = pieces.size();
      int nxt_entry = 0;
      for (const auto& [k, side] : at_node[end])
        if (!used[k]) {
          nxt = k;
          nxt_entry = side;
          break;
        }
      if (nxt == pieces.size()) break;
      cur = nxt;
      entry = nxt_entry;
    }
    for (std::size_t k = 1; k < br.points.size(); ++k)
      br.length += norm(br.points[k] - br.points[k - 1]);
    br.type = branch_class(topo.nodes[br.node0].type, topo.nodes[br.node1].type);
    topo.branches.push_back(std::move(br));
  };
  for (std::size_t n = 0; n < topo.nodes.size(); ++n) {
    if (topo.nodes[n].type == NodeType::V) continue;
    for (const auto& [k, side] : at_node[n])
      if (!used[k]) walk(k, side);
  }
  for (std::size_t k = 0; k < pieces.size(); ++k)
    if (!used[k]) walk(k, 0);
}

Topology Network::build() {
  Topology topo;
  find_meetings();
  resolve_ends();
  build_graph(topo);
  topo.overlaps = overlaps_;
  topo.snapped_ends = snapped_;
  topo.trimmed_overshoots = trimmed_;
  return topo;
}

void count(Topology& t) {
  for (const TopologyNode& n : t.nodes) {
    ++t.nodes_by_degree[n.degree];
    switch (n.type) {
      case NodeType::I:
        ++t.i_nodes;
        break;
      case NodeType::Y:
        ++t.y_nodes;
        break;
      case NodeType::X:
        ++t.x_nodes;
        break;
      case NodeType::E:
        ++t.e_nodes;
        break;
      case NodeType::V:
        ++t.v_nodes;
        break;
    }
  }
  for (const TopologyBranch& b : t.branches) ++t.branch_counts[static_cast<std::size_t>(b.type)];
  const double ni = static_cast<double>(t.i_nodes), ny = static_cast<double>(t.y_nodes),
               nx = static_cast<double>(t.x_nodes);
  t.traces_from_nodes = 0.5 * (ni + ny);
  t.branches_from_nodes = 0.5 * (ni + 3.0 * ny + 4.0 * nx);
  if (t.traces_from_nodes > 0.0) t.connections_per_line = 2.0 * (ny + nx) / t.traces_from_nodes;
  if (t.branches_from_nodes > 0.0)
    t.connections_per_branch = (3.0 * ny + 4.0 * nx) / t.branches_from_nodes;
}

}  // namespace

const char* to_string(NodeType type) {
  switch (type) {
    case NodeType::I:
      return "I";
    case NodeType::Y:
      return "Y";
    case NodeType::X:
      return "X";
    case NodeType::E:
      return "E";
    case NodeType::V:
      return "V";
  }
  return "?";
}

const char* to_string(BranchType type) {
  switch (type) {
    case BranchType::CC:
      return "C - C";
    case BranchType::CI:
      return "C - I";
    case BranchType::II:
      return "I - I";
    case BranchType::CE:
      return "C - E";
    case BranchType::IE:
      return "I - E";
    case BranchType::EE:
      return "E - E";
  }
  return "?";
}

double topology_tolerance(const FractureSet& set, const TopologyOptions& options) {
  if (options.tolerance >= 0.0) {
    if (!std::isfinite(options.tolerance))
      throw Error(fmt::format("topology: tolerance {} must be finite", options.tolerance));
    return options.tolerance;
  }
  const Box b = options.area ? options.area->bounds() : set.bounds();
  return b.empty() ? 0.0 : kDefaultRelativeTolerance * std::hypot(b.width(), b.height());
}

Topology build_topology(const FractureSet& set, const TopologyOptions& options) {
  if (!(options.tolerance >= 0.0) && options.tolerance != -1.0)
    throw Error(fmt::format("topology: tolerance {} must be >= 0", options.tolerance));
  const double tol = topology_tolerance(set, options);
  FractureSet traces;
  traces.y_axis = set.y_axis;
  traces.crs = set.crs;
  traces.domain = options.area;
  const FractureSet cut = options.area ? clip_to_domain(set, *options.area) : set;
  std::size_t dropped = 0;
  for (const Fracture& f : cut.fractures) {
    if (f.points.size() < 2 || !(f.length() > 2.0 * tol)) {
      ++dropped;
      continue;
    }
    traces.fractures.push_back(f);
  }
  std::size_t joins = 0;
  if (options.chain) {
    ChainResult c = chain_traces(traces, tol, options.area);
    traces = std::move(c.set);
    joins = c.joins;
  }
  Topology topo = Network(traces, tol, options.area).build();
  topo.tolerance = tol;
  topo.area = options.area;
  topo.traces = std::move(traces);
  topo.traces_dropped = dropped;
  topo.chained_joins = joins;
  count(topo);
  return topo;
}

}  // namespace demdfn
