// Junction placement by line fits and free-end extension (see node_refinement.hpp).
#include "imaging/node_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace demdfn {

namespace {

// Points of edge e ordered from `node` outwards.
std::vector<Vec2> from_node(const SkeletonGraph& g, int e, int side) {
  std::vector<Vec2> pts = g.edges[e].points;
  if (side == 1) std::reverse(pts.begin(), pts.end());
  return pts;
}

struct Line {
  Vec2 centre, direction;
  std::size_t first = 0;  // index (from the node) of the first fitted point
};

// Fits a line to the points whose arc distance from the node lies in [skip, skip + length].
bool fit_branch(const std::vector<Vec2>& pts, double skip, double length, Line& line) {
  std::vector<Vec2> sel;
  double run = 0.0;
  std::size_t first = 0;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    run += norm(pts[k] - pts[k - 1]);
    if (run < skip) continue;
    if (run > skip + length) break;
    if (sel.empty()) first = k;
    sel.push_back(pts[k]);
  }
  if (sel.size() < 4) return false;
  Vec2 c;
  for (const Vec2& p : sel) c = c + p;
  c = (1.0 / static_cast<double>(sel.size())) * c;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (const Vec2& p : sel) {
    const Vec2 d = p - c;
    sxx += d.x * d.x;
    sxy += d.x * d.y;
    syy += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  line.centre = c;
  line.direction = {std::cos(angle), std::sin(angle)};
  line.first = first;
  return true;
}

bool inside_mask(const Image8& m, Vec2 p) {
  const int c = static_cast<int>(std::floor(p.x)), r = static_cast<int>(std::floor(p.y));
  return m.inside(c, r) && m.at(c, r) != 0;
}

// Mask value at a point, bilinear between pixel centres (0 beyond the border).
double mask_at(const Image8& m, Vec2 p) {
  const double x = p.x - 0.5, y = p.y - 0.5;
  const int c = static_cast<int>(std::floor(x)), r = static_cast<int>(std::floor(y));
  const double fx = x - c, fy = y - r;
  auto v = [&](int cc, int rr) { return m.inside(cc, rr) && m.at(cc, rr) ? 1.0 : 0.0; };
  return (1 - fx) * (1 - fy) * v(c, r) + fx * (1 - fy) * v(c + 1, r) + (1 - fx) * fy * v(c, r + 1) +
         fx * fy * v(c + 1, r + 1);
}

void centre_edge(SkeletonGraph& g, int e, const Image8& mask, const WidthAt& width_at,
                 NodeRefinementReport& rep) {
  std::vector<Vec2>& pts = g.edges[e].points;
  const std::size_t n = pts.size();
  if (n < 3) return;
  const SkeletonEdge& edge = g.edges[e];
  // Arc distance of each point from the ends, to leave the junction zones alone.
  std::vector<double> from_a(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) from_a[k] = from_a[k - 1] + norm(pts[k] - pts[k - 1]);
  const double total = from_a[n - 1];
  auto zone = [&](int node) {
    const SkeletonNode& nd = g.nodes[node];
    if (nd.degree() < 3) return 0.0;
    return std::max(2.0, 1.5 * (width_at ? width_at(nd.position) : 2.0));
  };
  const double za = zone(edge.a), zb = zone(edge.b);
  const std::vector<Vec2> old = pts;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (from_a[k] < za || total - from_a[k] < zb) continue;
    const Vec2 t = old[std::min(n - 1, k + 2)] - old[k >= 2 ? k - 2 : 0];
    const double lt = norm(t);
    if (lt == 0.0) continue;
    const Vec2 nrm = perp((1.0 / lt) * t);
    const double reach = 2.0 * (width_at ? width_at(old[k]) : 3.0) + 2.0;
    auto edge_at = [&](double sign) {
      double s = 0.0;
      while (s < reach && mask_at(mask, old[k] + (sign * (s + 0.25)) * nrm) >= 0.5) s += 0.25;
      if (s >= reach) return -1.0;
      // Linear interpolation of the 0.5 crossing between s and s + 0.25.
      const double v0 = mask_at(mask, old[k] + (sign * s) * nrm);
      const double v1 = mask_at(mask, old[k] + (sign * (s + 0.25)) * nrm);
      return v0 > v1 ? s + 0.25 * (v0 - 0.5) / (v0 - v1) : s;
    };
    if (mask_at(mask, old[k]) < 0.5) continue;
    const double plus = edge_at(1.0), minus = edge_at(-1.0);
    if (plus < 0.0 || minus < 0.0) continue;
    const double shift = 0.5 * (plus - minus);
    if (std::abs(shift) > 1.5) continue;
    pts[k] = old[k] + shift * nrm;
    ++rep.points_centred;
  }
}

void refine_junction(SkeletonGraph& g, int n, const WidthAt& width_at,
                     const NodeRefinementOptions& o, NodeRefinementReport& rep) {
  SkeletonNode& node = g.nodes[n];
  const double width = width_at ? width_at(node.position) : 2.0;
  const double skip = std::max(2.0, 1.5 * width);
  struct Branch {
    int edge, side;
    bool fitted;
    Line line;
  };
  std::vector<Branch> branches;
  for (int e : node.edges) {
    const SkeletonEdge& edge = g.edges[e];
    if (edge.a == edge.b) return;  // loops: leave the node alone
    const int side = edge.a == n ? 0 : 1;
    Branch b{e, side, false, {}};
    b.fitted = fit_branch(from_node(g, e, side), skip, o.fit_length, b.line);
    branches.push_back(b);
  }
  // Least-squares point closest to all lines: sum (I - u u^T) p = sum (I - u u^T) c.
  double a11 = 0.0, a12 = 0.0, a22 = 0.0, b1 = 0.0, b2 = 0.0;
  std::size_t fitted = 0;
  for (const Branch& b : branches) {
    if (!b.fitted) continue;
    ++fitted;
    const Vec2 u = b.line.direction, c = b.line.centre;
    const double m11 = 1.0 - u.x * u.x, m12 = -u.x * u.y, m22 = 1.0 - u.y * u.y;
    a11 += m11;
    a12 += m12;
    a22 += m22;
    b1 += m11 * c.x + m12 * c.y;
    b2 += m12 * c.x + m22 * c.y;
  }
  const double det = a11 * a22 - a12 * a12;
  // det = sum over pairs of sin^2 of their angle: refuse when all lines are within ~15 deg.
  if (fitted < 2 || det < 0.07 * static_cast<double>(fitted)) return;
  const Vec2 p{(a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det};
  if (norm(p - node.position) > std::max(3.0, 2.0 * width)) return;
  node.position = p;
  for (const Branch& b : branches) {
    std::vector<Vec2>& pts = g.edges[b.edge].points;
    if (b.side == 1) std::reverse(pts.begin(), pts.end());
    // Drop the points before the fitted part (keep at least the far end); a branch too short
    // to fit only has its first point moved.
    const std::size_t cut = b.fitted ? std::min(b.line.first, pts.size() - 1) : 1;
    pts.erase(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(cut));
    pts.insert(pts.begin(), p);
    if (b.side == 1) std::reverse(pts.begin(), pts.end());
  }
  ++rep.junctions_moved;
}

void extend_end(SkeletonGraph& g, int n, const Image8& mask, const WidthAt& width_at,
                const NodeRefinementOptions& o, NodeRefinementReport& rep) {
  SkeletonNode& node = g.nodes[n];
  const int e = node.edges[0];
  const Vec2 d = arriving_direction(g, e, n, o.direction_length);
  if (norm(d) == 0.0) return;
  const double width = width_at ? width_at(node.position) : 1.0;
  const double half = 0.5 * width;
  const double limit = std::max(6.0, 4.0 * width);
  double t = 0.0;
  const double step = 0.25;
  while (t < limit + half && inside_mask(mask, node.position + (t + step) * d)) t += step;
  // The last inside sample lies within a step of the mask's edge: the tip's centre is half
  // a width back from the edge.
  const double extend = std::min(limit, t + 0.5 * step - half);
  if (extend <= 0.25) return;
  const Vec2 p = node.position + extend * d;
  SkeletonEdge& edge = g.edges[e];
  if (edge.a == n)
    edge.points.insert(edge.points.begin(), p);
  else
    edge.points.push_back(p);
  node.position = p;
  ++rep.ends_extended;
  rep.end_extension += extend;
}

}  // namespace

NodeRefinementReport refine_nodes(SkeletonGraph& g, const Image8& mask, const WidthAt& width_at,
                                  const NodeRefinementOptions& o) {
  NodeRefinementReport rep;
  if (o.centre)
    for (int e = 0; e < static_cast<int>(g.edges.size()); ++e)
      if (g.edges[e].alive) centre_edge(g, e, mask, width_at, rep);
  for (int n = 0; n < static_cast<int>(g.nodes.size()); ++n) {
    if (!g.nodes[n].alive) continue;
    if (o.junctions && g.nodes[n].degree() >= 3) refine_junction(g, n, width_at, o, rep);
    if (o.ends && g.nodes[n].degree() == 1) extend_end(g, n, mask, width_at, o, rep);
  }
  return rep;
}

}  // namespace demdfn
