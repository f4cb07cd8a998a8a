// Topology of a fracture-trace network as fractopo (Ovaskainen et al. 2022) computes it after
// Sanderson & Nixon (2015): nodes, branches and their classes, inside an optional target area.
//
//   network   the traces cut at the target area's boundary (a piece per part inside), traces
//             not longer than twice the tolerance dropped, and optionally chained: traces
//             meeting end to end at a point no third trace touches are joined into one.
//   snapping  an end within `tolerance` of another trace touches it, at the nearest point
//             (an undershoot, or an end exactly on it). An end that lies past a crossing with
//             that trace, on a tail that stays within the tolerance of it all along (an
//             overshoot, at any angle), is cut back to the crossing: the trace abuts there.
//             So each meeting of two traces is one node, whatever the tolerance.
//   nodes     the network's ends and meeting points; points within the tolerance of each other
//             are one node. Its degree counts the branch ends there. E: within the tolerance
//             of the area's boundary; otherwise I (degree 1), V (2: two traces end to end, no
//             Sanderson-Nixon class; chaining removes them), Y (3), X (4 or more).
//   branches  the pieces of traces between nodes, joined through V nodes; classed by their end
//             nodes, I, E or C (connected: Y or X): C - C, C - I, I - I, C - E, I - E, E - E.
//
// Collinear overlaps of two traces create no node and are counted apart. Intersections of a
// trace with itself are ignored. Results do not depend on the order of the traces except for
// which point represents a node of several points (the first found, deterministically).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

enum class NodeType : std::uint8_t { I, Y, X, E, V };
const char* to_string(NodeType type);

enum class BranchType : std::uint8_t { CC, CI, II, CE, IE, EE };
inline constexpr std::size_t kBranchTypes = 6;
const char* to_string(BranchType type);  // "C - C", as fractopo writes them

// The default snapping tolerance: 1e-6 of the diagonal of the area (or of the traces' bounding
// box). Far above floating-point noise in the coordinates, including the 1e-8 m left by GIS
// snapping in a map tens of metres wide, and far below any mapping precision (one pixel of
// an image 10^4 pixels wide is 1e-4 of it).
inline constexpr double kDefaultRelativeTolerance = 1e-6;

struct TopologyOptions {
  double tolerance = -1.0;     // negative: the default above
  std::optional<Domain> area;  // the target area; none: every trace whole, no E nodes
  bool chain = false;          // join traces meeting end to end at degree-2 points
};

struct TopologyNode {
  NodeType type = NodeType::I;
  Vec2 position;
  std::uint32_t degree = 0;           // branch ends at the node
  std::vector<std::uint32_t> traces;  // network traces meeting here, ascending
};

struct TopologyBranch {
  std::vector<Vec2> points;  // from node0 to node1
  std::uint32_t trace = 0;   // the network trace it starts on
  std::uint32_t node0 = 0, node1 = 0;
  BranchType type = BranchType::II;
  double length = 0.0;
};

struct Topology {
  double tolerance = 0.0;
  std::optional<Domain> area;
  FractureSet traces;              // the network's traces (cut, filtered, chained), y up as given
  std::size_t traces_dropped = 0;  // traces not longer than twice the tolerance
  std::size_t chained_joins = 0;   // end-to-end joins made by chaining
  std::size_t snapped_ends = 0;    // ends that touch another trace only within the tolerance
  std::size_t trimmed_overshoots = 0;
  std::size_t overlaps = 0;  // pairs of traces with a collinear common part

  std::vector<TopologyNode> nodes;
  std::vector<TopologyBranch> branches;
  std::size_t i_nodes = 0, y_nodes = 0, x_nodes = 0, e_nodes = 0, v_nodes = 0;
  std::array<std::size_t, kBranchTypes> branch_counts{};  // by BranchType
  std::map<std::uint32_t, std::size_t> nodes_by_degree;

  // Sanderson & Nixon (2015), as fractopo reports them: traces N_L = (N_I + N_Y) / 2,
  // branches N_B = (N_I + 3 N_Y + 4 N_X) / 2, connections per trace (line)
  // C_L = 2 (N_Y + N_X) / N_L and per branch C_B = (3 N_Y + 4 N_X) / N_B (0 when undefined).
  double traces_from_nodes = 0.0;
  double branches_from_nodes = 0.0;
  double connections_per_line = 0.0;
  double connections_per_branch = 0.0;
};

// Throws demdfn::Error for a negative or non-finite tolerance other than the default marker.
Topology build_topology(const FractureSet& set, const TopologyOptions& options = {});

// The tolerance build_topology uses for these options.
double topology_tolerance(const FractureSet& set, const TopologyOptions& options);

}  // namespace demdfn
