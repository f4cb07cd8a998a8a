// Topology of a fracture network (Sanderson & Nixon 2015): I, Y and X nodes.
//   I node: an end of a fracture that touches no other fracture;
//   Y node: an end of a fracture lying on another fracture (abutting / T / splay); ends that
//           coincide (within tol) form a single node;
//   X node: a point where two fractures cross away from their ends (crossings at interior
//           polyline vertices included, counted once).
// A fracture's ends are its first and last points; intersections of a polyline with itself
// are ignored. With tol = 0 every test is exact on the given coordinates; with tol > 0 an
// end within tol of another fracture touches it. Collinear overlaps of two fractures away
// from their ends create no node and are counted apart.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

enum class NodeType : std::uint8_t { I, Y, X };
const char* to_string(NodeType type);

struct TopologyNode {
  NodeType type = NodeType::I;
  Vec2 position;
  std::uint32_t fracture = 0;  // index in the set (for X: the first of the two)
  std::int64_t other = -1;     // X: index of the other fracture; Y: one fracture touched
};

struct Topology {
  std::size_t i_nodes = 0, y_nodes = 0, x_nodes = 0;
  std::size_t overlaps = 0;  // collinear overlaps between fractures (no node)
  std::vector<TopologyNode> nodes;
  // Sanderson & Nixon (2015): connections per line C_L = 4 (N_Y + N_X) / (N_I + N_Y) and per
  // branch C_B = (3 N_Y + 4 N_X) / N_B with N_B = (N_I + 3 N_Y + 4 N_X) / 2 (0 when undefined).
  double connections_per_line = 0.0;
  double connections_per_branch = 0.0;
  double branches = 0.0;
};

// Classifies the nodes of the whole set; with `area`, only nodes inside it are counted.
Topology classify_nodes(const FractureSet& set, double tol = 0.0, const Domain* area = nullptr);

}  // namespace demdfn
