// Topology (dfn/topology.hpp) on hand-checked networks: crossings, abutments at every angle
// with overshoots and undershoots on both sides of the tolerance, shared vertices, ends on
// the target area's boundary (E), chaining, and the counts fractopo defines.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "dfn/placements.hpp"
#include "dfn/topology.hpp"

namespace demdfn {
namespace {

Fracture polyline(std::int64_t id, std::vector<Vec2> pts) {
  Fracture f;
  f.id = id;
  f.points = std::move(pts);
  return f;
}

std::size_t junctions(const Topology& t) {
  return t.y_nodes + t.x_nodes;
}

std::size_t branches_of(const Topology& t, BranchType b) {
  return t.branch_counts[static_cast<std::size_t>(b)];
}

TopologyOptions with_tolerance(double tol) {
  TopologyOptions o;
  o.tolerance = tol;
  return o;
}

TEST(DfnTopology, CrossingAbuttingEndToEndAndIsolatedTraces) {
  // A: horizontal 0..10 at y = 5; B crosses A (X); C ends on A from above (Y, a T); D and E
  // meet end to end at (20, 20) (degree 2: a V node, not a Y); F isolated (two I).
  const FractureSet s = explicit_segments({{0, 5, 10, 5},
                                           {3, 0, 3, 10},
                                           {7, 5, 7, 9},
                                           {15, 20, 20, 20},
                                           {20, 20, 22, 25},
                                           {30, 30, 31, 31}});
  const Topology t = build_topology(s, with_tolerance(0.0));
  EXPECT_EQ(t.x_nodes, 1u);
  EXPECT_EQ(t.y_nodes, 1u);
  EXPECT_EQ(t.v_nodes, 1u);
  EXPECT_EQ(t.e_nodes, 0u);
  // Free ends: A (2), B (2), C top (1), D left (1), E top (1), F (2).
  EXPECT_EQ(t.i_nodes, 9u);
  EXPECT_EQ(t.nodes_by_degree.at(4), 1u);
  EXPECT_EQ(t.nodes_by_degree.at(3), 1u);
  EXPECT_EQ(t.nodes_by_degree.at(2), 1u);
  // N_L = (9 + 1) / 2, N_B = (9 + 3 + 4) / 2; C_L = 2 (1 + 1) / 5, C_B = (3 + 4) / 8.
  EXPECT_DOUBLE_EQ(t.traces_from_nodes, 5.0);
  EXPECT_DOUBLE_EQ(t.branches_from_nodes, 8.0);
  EXPECT_DOUBLE_EQ(t.connections_per_line, 0.8);
  EXPECT_DOUBLE_EQ(t.connections_per_branch, 7.0 / 8.0);
  // Branches: A 3 (0-3, 3-7, 7-10), B 2, C 1, D+E one through the V node, F 1.
  EXPECT_EQ(t.branches.size(), 8u);
  EXPECT_EQ(branches_of(t, BranchType::CC), 1u);  // A between the X and the Y
  EXPECT_EQ(branches_of(t, BranchType::CI), 5u);
  EXPECT_EQ(branches_of(t, BranchType::II), 2u);  // D+E, F
  for (const TopologyNode& n : t.nodes) {
    if (n.type == NodeType::X) {
      EXPECT_DOUBLE_EQ(n.position.x, 3.0);
      EXPECT_DOUBLE_EQ(n.position.y, 5.0);
      EXPECT_EQ(n.traces, (std::vector<std::uint32_t>{0, 1}));
    }
  }
  double branch_length = 0.0;
  for (const TopologyBranch& b : t.branches) branch_length += b.length;
  EXPECT_NEAR(branch_length, s.total_length(), 1e-12);
}

TEST(DfnTopology, ChainingJoinsTracesMeetingEndToEnd) {
  // One fracture digitised as three segments, a fourth segment ending on the middle joint
  // (a real Y: not chained there), and a two-piece fracture crossing nothing.
  const FractureSet s = explicit_segments(
      {{0, 0, 1, 0}, {1, 0, 2, 0}, {2, 0, 3, 0}, {2, 0, 2, 1}, {10, 0, 11, 1}, {11, 1, 12, 1}});
  const Topology plain = build_topology(s, with_tolerance(0.0));
  EXPECT_EQ(plain.v_nodes, 2u);  // (1, 0) and (11, 1)
  EXPECT_EQ(plain.y_nodes, 1u);  // (2, 0): three ends
  EXPECT_EQ(plain.i_nodes, 5u);  // (0, 0), (3, 0), (2, 1), (10, 0), (12, 1)
  EXPECT_EQ(plain.chained_joins, 0u);
  TopologyOptions o = with_tolerance(0.0);
  o.chain = true;
  const Topology chained = build_topology(s, o);
  EXPECT_EQ(chained.chained_joins, 2u);
  EXPECT_EQ(chained.traces.size(), 4u);
  EXPECT_EQ(chained.v_nodes, 0u);
  EXPECT_EQ(chained.y_nodes, 1u);
  EXPECT_EQ(chained.i_nodes, 5u);
  // Branches are the same either way: they run through V nodes.
  EXPECT_EQ(plain.branches.size(), chained.branches.size());
  ASSERT_EQ(chained.traces.fractures[0].points.size(), 3u);  // (0,0) (1,0) (2,0)
  EXPECT_EQ(chained.traces.fractures[0].points.back(), (Vec2{2, 0}));
}

// The crossing of the issue: B crosses A at 20 degrees at (0.0017, 0) and runs on 0.2 past
// it, its end 0.068 from A. One node at every tolerance: an X (the end free) while the end is
// farther than the tolerance from A, a Y where B abuts A once it is within it (its tail cut back).
TEST(DfnTopology, ObliqueOvershootIsOneNodeAtEveryTolerance) {
  FractureSet s;
  s.fractures.push_back(polyline(0, {{-1, 0}, {1, 0}}));
  s.fractures.push_back(polyline(1, {{-0.94, -0.34}, {0.19, 0.068}}));
  const Vec2 crossing{-0.94 + 1.13 * 0.34 / 0.408, 0.0};
  for (double tol = 0.0; tol <= 0.3; tol += 0.005) {
    const Topology t = build_topology(s, with_tolerance(tol));
    EXPECT_EQ(junctions(t), 1u) << "tolerance " << tol;
    if (tol < 0.068) {
      EXPECT_EQ(t.x_nodes, 1u) << tol;
      EXPECT_EQ(t.i_nodes, 4u) << tol;
      EXPECT_EQ(branches_of(t, BranchType::CI), 4u) << tol;
    } else {
      EXPECT_EQ(t.y_nodes, 1u) << tol;
      EXPECT_EQ(t.i_nodes, 3u) << tol;
      EXPECT_EQ(t.trimmed_overshoots, 1u) << tol;
      EXPECT_EQ(branches_of(t, BranchType::CI), 3u) << tol;
    }
    for (const TopologyNode& n : t.nodes) {
      if (n.degree > 1) {
        EXPECT_NEAR(norm(n.position - crossing), 0.0, 1e-12) << "the crossing, at " << tol;
      }
    }
  }
}

// A trace B ending near a horizontal trace A at angle theta: exactly on it, short of it
// (undershoot) or past it (overshoot) by delta along B, so that its end is delta sin(theta)
// from A. With the tolerance above that distance B abuts A: one Y; below, an undershoot
// leaves B free (no junction) and an overshoot is an X.
TEST(DfnTopology, AbutmentsAtEveryAngleAroundTheTolerance) {
  const double delta = 0.01;
  for (int deg = 3; deg <= 177; deg += 6) {
    const double th = deg * std::numbers::pi / 180.0;
    const Vec2 dir{std::cos(th), std::sin(th)};
    const double d = delta * std::sin(th);
    for (int kind = 0; kind < 3; ++kind) {  // 0 exact, 1 undershoot, 2 overshoot
      const double start = kind == 0 ? 0.0 : (kind == 1 ? delta : -delta);
      FractureSet s;
      s.fractures.push_back(polyline(0, {{-1, 0}, {1, 0}}));
      s.fractures.push_back(polyline(1, {start * dir, (start + 1.0) * dir}));
      for (double factor : {0.5, 2.0}) {
        const double tol = factor * d;
        const Topology t = build_topology(s, with_tolerance(tol));
        const std::string what = "angle " + std::to_string(deg) + ", kind " + std::to_string(kind) +
                                 ", tolerance " + std::to_string(tol);
        if (kind == 0 || factor > 1.0) {
          EXPECT_EQ(t.y_nodes, 1u) << what;
          EXPECT_EQ(t.x_nodes, 0u) << what;
          EXPECT_EQ(t.i_nodes, 3u) << what;
          // The node: the crossing for an overshoot, the nearest point of A for an undershoot.
          const Vec2 want = kind == 1 ? Vec2{delta * dir.x, 0.0} : Vec2{0.0, 0.0};
          for (const TopologyNode& n : t.nodes) {
            if (n.type == NodeType::Y) {
              EXPECT_NEAR(norm(n.position - want), 0.0, 1e-12) << what;
            }
          }
        } else if (kind == 1) {
          EXPECT_EQ(junctions(t), 0u) << what;
          EXPECT_EQ(t.i_nodes, 4u) << what;
        } else {
          EXPECT_EQ(t.x_nodes, 1u) << what;
          EXPECT_EQ(t.y_nodes, 0u) << what;
          EXPECT_EQ(t.i_nodes, 4u) << what;
        }
      }
    }
  }
}

TEST(DfnTopology, SharedVerticesCountOnce) {
  // B crosses A through a vertex of each; C touches A at A's vertex without crossing it
  // (a kiss: four branches meet, an X); D ends on A's vertex (a Y).
  FractureSet s;
  s.fractures.push_back(polyline(0, {{0, 0}, {5, 0}, {10, 0}, {15, 0}}));
  s.fractures.push_back(polyline(1, {{5, -3}, {5, 0}, {6, 3}}));
  s.fractures.push_back(polyline(2, {{8, 3}, {10, 0}, {12, 3}}));
  s.fractures.push_back(polyline(3, {{15, 0}, {15, 4}}));
  const Topology t = build_topology(s, with_tolerance(0.0));
  EXPECT_EQ(t.x_nodes, 2u);
  EXPECT_EQ(t.y_nodes, 0u);  // D starts on A's end: two ends, a V
  EXPECT_EQ(t.v_nodes, 1u);
  EXPECT_EQ(t.i_nodes, 6u);  // A's start, B's and C's two ends, D's top
  EXPECT_EQ(t.nodes.size(), 9u);
  // With a tolerance, the same (no point is near another).
  const Topology loose = build_topology(s, with_tolerance(0.1));
  EXPECT_EQ(loose.x_nodes, 2u);
  EXPECT_EQ(loose.i_nodes, 6u);
}

TEST(DfnTopology, ThreeEndsAtOnePointAreOneY) {
  const FractureSet s = explicit_segments({{0, 0, 1, 1}, {1, 1, 2, 0}, {1, 1, 1, 3}});
  const Topology t = build_topology(s, with_tolerance(0.0));
  EXPECT_EQ(t.y_nodes, 1u);
  EXPECT_EQ(t.i_nodes, 3u);
  EXPECT_EQ(branches_of(t, BranchType::CI), 3u);
  // Ends a little apart are the same node within the tolerance, and none without.
  const FractureSet near = explicit_segments({{0, 0, 1, 1}, {1.001, 1, 2, 0}, {1, 1.001, 1, 3}});
  EXPECT_EQ(build_topology(near, with_tolerance(0.01)).y_nodes, 1u);
  EXPECT_EQ(build_topology(near, with_tolerance(0.0)).y_nodes, 0u);
}

TEST(DfnTopology, EndsOnTheAreaBoundaryAreENodes) {
  // In [0, 10]^2: A runs in from the left (cut: E at (0, 5)) and ends inside (I); B crosses
  // the whole area (E, E) and A (X); C is inside (I, I); D ends exactly on the top side (E).
  const FractureSet s =
      explicit_segments({{-5, 5, 5, 5}, {3, -2, 3, 12}, {6, 1, 9, 4}, {8, 7, 8, 10}});
  TopologyOptions o = with_tolerance(0.0);
  o.area = Domain::rectangle(0, 0, 10, 10);
  const Topology t = build_topology(s, o);
  EXPECT_EQ(t.e_nodes, 4u);
  EXPECT_EQ(t.x_nodes, 1u);
  EXPECT_EQ(t.i_nodes, 4u);
  EXPECT_EQ(t.y_nodes, 0u);
  EXPECT_EQ(branches_of(t, BranchType::CE), 3u);  // A left of B, B below and above A
  EXPECT_EQ(branches_of(t, BranchType::CI), 1u);  // A right of B
  EXPECT_EQ(branches_of(t, BranchType::II), 1u);  // C
  EXPECT_EQ(branches_of(t, BranchType::IE), 1u);  // D
  EXPECT_EQ(t.traces.size(), 4u);
  EXPECT_NEAR(t.traces.total_length(), 5 + 10 + std::sqrt(18.0) + 3, 1e-12);
  // Without an area the same ends are I, and the traces whole.
  const Topology whole = build_topology(s, with_tolerance(0.0));
  EXPECT_EQ(whole.e_nodes, 0u);
  EXPECT_EQ(whole.i_nodes, 8u);
}

TEST(DfnTopology, PolygonAreaCutsTracesIntoPiecesWithENodes) {
  // A U-shaped area: a trace across both arms is cut into two pieces, four E nodes.
  const Domain u =
      Domain::polygon({{{0, 0}, {9, 0}, {9, 9}, {6, 9}, {6, 3}, {3, 3}, {3, 9}, {0, 9}}});
  EXPECT_DOUBLE_EQ(u.area(), 81.0 - 18.0);
  const FractureSet s = explicit_segments({{-1, 6, 10, 6}, {1, 1, 8, 1}});
  TopologyOptions o = with_tolerance(0.0);
  o.area = u;
  const Topology t = build_topology(s, o);
  EXPECT_EQ(t.traces.size(), 3u);
  EXPECT_EQ(t.e_nodes, 4u);
  EXPECT_EQ(t.i_nodes, 2u);
  EXPECT_EQ(branches_of(t, BranchType::EE), 2u);
  EXPECT_NEAR(t.traces.total_length(), 3 + 3 + 7, 1e-12);
}

TEST(DfnTopology, OverlapsAreCountedApart) {
  const FractureSet s = explicit_segments({{0, 0, 10, 0}, {4, 0, 6, 0}, {0, 5, 10, 5}});
  const Topology t = build_topology(s, with_tolerance(0.0));
  EXPECT_EQ(t.overlaps, 1u);
}

TEST(DfnTopology, DefaultToleranceScalesWithTheMap) {
  const FractureSet s = explicit_segments({{0, 0, 30, 40}});
  EXPECT_DOUBLE_EQ(topology_tolerance(s, {}), 50.0 * kDefaultRelativeTolerance);
  TopologyOptions o;
  o.area = Domain::rectangle(0, 0, 300, 400);
  EXPECT_DOUBLE_EQ(topology_tolerance(s, o), 500.0 * kDefaultRelativeTolerance);
  EXPECT_THROW(build_topology(s, with_tolerance(-2.0)), Error);
  EXPECT_THROW(build_topology(s, with_tolerance(std::nan(""))), Error);
}

TEST(DfnTopology, ShortTracesAreDropped) {
  const FractureSet s = explicit_segments({{0, 0, 10, 0}, {5, 1, 5, 1.15}});
  const Topology t = build_topology(s, with_tolerance(0.1));
  EXPECT_EQ(t.traces_dropped, 1u);
  EXPECT_EQ(t.traces.size(), 1u);
}

}  // namespace
}  // namespace demdfn
