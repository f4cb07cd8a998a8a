// Topology (dfn/topology.hpp) against an independent brute-force oracle on random networks of
// straight traces: 40 traces in a 100 x 100 map, half of them made to abut another trace at a
// random angle exactly, undershooting or overshooting it by half the tolerance (Y), or by five
// times the tolerance (a free end or a crossing), optionally cut by a target area (E). The
// oracle looks at every end and every pair of traces by the definitions alone (an end within
// the tolerance of another trace abuts it; two traces crossing away from their ends make an X;
// an end cut by the area is E; a trace's branches run between the nodes along it) and never
// calls the library's geometry. Networks whose reading would depend on how a distance near
// the tolerance rounds are redrawn: every end-to-trace distance, crossing-to-end distance and
// node spacing is either below 0.6 tolerance or above 3 tolerances.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "core/rng.hpp"
#include "dfn/topology.hpp"

namespace demdfn {
namespace {

constexpr double kTol = 0.01;  // snapping tolerance, map 100 wide
constexpr double kNear = 0.6;  // x kTol: a touch
constexpr double kFar = 3.0;   // x kTol: clearly apart

struct Seg {
  std::array<Vec2, 2> end;
  std::array<bool, 2> cut{false, false};  // the end is where the area cut the trace
};

double dist_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return norm(p - (a + t * d));
}

Vec2 foot_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  return a + std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0) * d;
}

// The crossing point of two segments (both parameters in [0, 1]), if any.
std::optional<Vec2> crossing(const Seg& s, const Seg& q) {
  const Vec2 r = s.end[1] - s.end[0], u = q.end[1] - q.end[0];
  const double den = r.x * u.y - r.y * u.x;
  if (std::abs(den) < 1e-12) return std::nullopt;
  const Vec2 w = q.end[0] - s.end[0];
  const double t = (w.x * u.y - w.y * u.x) / den, v = (w.x * r.y - w.y * r.x) / den;
  if (t < 0 || t > 1 || v < 0 || v > 1) return std::nullopt;
  return s.end[0] + t * r;
}

bool ambiguous(double d) {
  return d > kNear * kTol && d < kFar * kTol;
}

struct Oracle {
  std::size_t i = 0, y = 0, x = 0, e = 0;
  std::array<std::size_t, kBranchTypes> branches{};
  bool clear = true;  // false: some distance is near the tolerance; redraw
};

enum class End : std::uint8_t { I, E, C };

BranchType type_of(End a, End b) {
  if (a > b) std::swap(a, b);
  if (a == End::I && b == End::I) return BranchType::II;
  if (a == End::I && b == End::E) return BranchType::IE;
  if (a == End::I) return BranchType::CI;
  if (a == End::E && b == End::E) return BranchType::EE;
  if (a == End::E) return BranchType::CE;
  return BranchType::CC;
}

// Classifies every end and crossing of `segs` (cut to the area if there is one) by the
// definitions.
Oracle classify(const std::vector<Seg>& segs, const std::optional<Domain>& area) {
  Oracle o;
  const std::size_t n = segs.size();
  std::vector<Vec2> nodes;                  // every node point, for the spacing check
  std::vector<std::size_t> interior(n, 0);  // nodes inside each trace
  std::vector<std::array<End, 2>> ends(n, {End::I, End::I});
  for (std::size_t k = 0; k < n; ++k)
    for (int w = 0; w < 2; ++w) {
      const Vec2 p = segs[k].end[w];
      if (segs[k].cut[w]) {
        ends[k][w] = End::E;
        ++o.e;
        nodes.push_back(p);
        for (std::size_t j = 0; j < n; ++j)
          if (j != k && dist_to_segment(p, segs[j].end[0], segs[j].end[1]) < kFar * kTol)
            o.clear = false;  // another trace at the area's edge
        continue;
      }
      if (area && ambiguous(area->boundary_distance(p))) o.clear = false;
      if (area && area->boundary_distance(p) <= kNear * kTol) o.clear = false;
      std::size_t touches = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (j == k) continue;
        const double d = dist_to_segment(p, segs[j].end[0], segs[j].end[1]);
        if (ambiguous(d)) o.clear = false;
        if (d > kNear * kTol) continue;
        ++touches;
        const Vec2 f = foot_on_segment(p, segs[j].end[0], segs[j].end[1]);
        // Not near j's ends (that would be end to end, or three ends at one point).
        if (norm(f - segs[j].end[0]) < kFar * kTol || norm(f - segs[j].end[1]) < kFar * kTol)
          o.clear = false;
        ++interior[j];
      }
      if (touches > 1) o.clear = false;
      ends[k][w] = touches ? End::C : End::I;
      (touches ? o.y : o.i) += 1;
      nodes.push_back(p);
    }
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = k + 1; j < n; ++j) {
      const std::optional<Vec2> c = crossing(segs[k], segs[j]);
      if (!c) continue;
      double nearest_end = 1e300;
      for (const Seg* s : {&segs[k], &segs[j]})
        for (const Vec2& p : s->end) nearest_end = std::min(nearest_end, norm(*c - p));
      if (ambiguous(nearest_end)) o.clear = false;
      if (nearest_end <= kNear * kTol) continue;  // an abutment, counted at its end
      ++o.x;
      ++interior[k];
      ++interior[j];
      nodes.push_back(*c);
      if (area && area->boundary_distance(*c) < kFar * kTol) o.clear = false;
    }
  // Distinct nodes, clearly apart.
  for (std::size_t a = 0; a < nodes.size(); ++a)
    for (std::size_t b = a + 1; b < nodes.size(); ++b)
      if (ambiguous(norm(nodes[a] - nodes[b]))) o.clear = false;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t m = interior[k];
    if (m == 0) {
      ++o.branches[static_cast<std::size_t>(type_of(ends[k][0], ends[k][1]))];
      continue;
    }
    ++o.branches[static_cast<std::size_t>(type_of(ends[k][0], End::C))];
    ++o.branches[static_cast<std::size_t>(type_of(End::C, ends[k][1]))];
    o.branches[static_cast<std::size_t>(BranchType::CC)] += m - 1;
  }
  return o;
}

// Clip a segment to the rectangle (Liang-Barsky); cut ends are flagged.
std::optional<Seg> clip(const Seg& s, const Domain& r) {
  double t0 = 0, t1 = 1;
  const Vec2 d = s.end[1] - s.end[0];
  const std::array<double, 4> p{-d.x, d.x, -d.y, d.y};
  const std::array<double, 4> q{s.end[0].x - r.x0, r.x1 - s.end[0].x, s.end[0].y - r.y0,
                                r.y1 - s.end[0].y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return std::nullopt;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  if (t0 >= t1) return std::nullopt;
  Seg c;
  c.end = {s.end[0] + t0 * d, s.end[0] + t1 * d};
  c.cut = {t0 > 0, t1 < 1};
  return c;
}

// A random trace; with probability 1/2 its second end placed on a random earlier trace, at a
// random angle (not within 10 degrees of parallel), then moved along itself by one of
// 0, +-0.5 and +-5 tolerances.
Seg random_trace(Rng& rng, const std::vector<Seg>& earlier) {
  const double a = rng.uniform(0, std::numbers::pi), len = rng.uniform(8, 40);
  const Vec2 d{std::cos(a), std::sin(a)};
  Seg s;
  if (earlier.empty() || rng.uniform() < 0.5) {
    const Vec2 c{rng.uniform(0, 100), rng.uniform(0, 100)};
    s.end = {c - 0.5 * len * d, c + 0.5 * len * d};
    return s;
  }
  const Seg& j =
      earlier[static_cast<std::size_t>(rng.uniform() * static_cast<double>(earlier.size()))];
  const Vec2 u = j.end[1] - j.end[0];
  const double sin_angle = std::abs(u.x * d.y - u.y * d.x) / norm(u);
  if (sin_angle < std::sin(10.0 * std::numbers::pi / 180)) return random_trace(rng, earlier);
  const Vec2 on = j.end[0] + rng.uniform(0.1, 0.9) * u;
  static constexpr std::array<double, 5> kShift{0.0, 0.5, -0.5, 5.0, -5.0};
  const double shift = kShift[static_cast<std::size_t>(rng.uniform() * 5)] * kTol;
  s.end = {on - len * d, on + shift * d};
  return s;
}

FractureSet as_set(const std::vector<Seg>& segs) {
  FractureSet s;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    Fracture f;
    f.id = static_cast<std::int64_t>(k);
    f.points = {segs[k].end[0], segs[k].end[1]};
    s.fractures.push_back(f);
  }
  return s;
}

// Draws a network of `n` traces that the oracle reads without ambiguity, inside `area` if
// given (the traces as drawn; `clipped` gets the pieces inside).
std::vector<Seg> draw_network(Rng& rng, std::size_t n, const std::optional<Domain>& area,
                              std::vector<Seg>& clipped) {
  std::vector<Seg> segs;
  while (segs.size() < n) {
    segs.push_back(random_trace(rng, segs));
    std::vector<Seg> inside;
    bool ok = true;
    for (const Seg& s : segs) {
      if (!area) {
        inside.push_back(s);
        continue;
      }
      const std::optional<Seg> c = clip(s, *area);
      // A sliver inside, or a trace outside ending near the boundary: redraw.
      if (c && norm(c->end[1] - c->end[0]) < 10 * kTol) ok = false;
      if (c)
        inside.push_back(*c);
      else if (area->boundary_distance(s.end[0]) < kFar * kTol ||
               area->boundary_distance(s.end[1]) < kFar * kTol)
        ok = false;
    }
    if (!ok || !classify(inside, area).clear) {
      segs.pop_back();
      continue;
    }
    clipped = std::move(inside);
  }
  return segs;
}

void expect_matches(const Topology& t, const Oracle& o) {
  EXPECT_EQ(t.i_nodes, o.i);
  EXPECT_EQ(t.y_nodes, o.y);
  EXPECT_EQ(t.x_nodes, o.x);
  EXPECT_EQ(t.e_nodes, o.e);
  EXPECT_EQ(t.v_nodes, 0u);
  for (std::size_t b = 0; b < kBranchTypes; ++b)
    EXPECT_EQ(t.branch_counts[b], o.branches[b]) << to_string(static_cast<BranchType>(b));
  std::size_t all = 0;
  for (std::size_t b : o.branches) all += b;
  EXPECT_EQ(t.branches.size(), all);
  // Sanderson & Nixon's counts from the nodes, as fractopo defines them.
  const auto i = static_cast<double>(o.i), y = static_cast<double>(o.y);
  const auto x = static_cast<double>(o.x);
  EXPECT_DOUBLE_EQ(t.traces_from_nodes, (i + y) / 2.0);
  EXPECT_DOUBLE_EQ(t.branches_from_nodes, (i + 3.0 * y + 4.0 * x) / 2.0);
}

TEST(DfnTopologyOracle, RandomNetworksMatchTheBruteForceCount) {
  std::size_t y_total = 0, x_total = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Rng rng(seed);
    std::vector<Seg> clipped;
    const std::vector<Seg> segs = draw_network(rng, 40, std::nullopt, clipped);
    const Oracle o = classify(segs, std::nullopt);
    ASSERT_TRUE(o.clear);
    TopologyOptions opt;
    opt.tolerance = kTol;
    expect_matches(build_topology(as_set(segs), opt), o);
    // The same network with the traces in reverse order and each drawn backwards.
    std::vector<Seg> flipped(segs.rbegin(), segs.rend());
    for (Seg& s : flipped) std::swap(s.end[0], s.end[1]);
    expect_matches(build_topology(as_set(flipped), opt), o);
    y_total += o.y;
    x_total += o.x;
  }
  // The networks exercise both kinds of meeting (about 20 Y and 15 X each).
  EXPECT_GT(y_total, 12u * 10);
  EXPECT_GT(x_total, 12u * 5);
}

TEST(DfnTopologyOracle, RandomNetworksInATargetAreaMatchTheBruteForceCount) {
  const Domain area = Domain::rectangle(15, 15, 85, 85);
  std::size_t e_total = 0;
  for (std::uint64_t seed = 101; seed <= 110; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Rng rng(seed);
    std::vector<Seg> clipped;
    const std::vector<Seg> segs = draw_network(rng, 40, area, clipped);
    const Oracle o = classify(clipped, area);
    ASSERT_TRUE(o.clear);
    TopologyOptions opt;
    opt.tolerance = kTol;
    opt.area = area;
    expect_matches(build_topology(as_set(segs), opt), o);
    e_total += o.e;
  }
  EXPECT_GT(e_total, 10u * 5);
}

}  // namespace
}  // namespace demdfn
