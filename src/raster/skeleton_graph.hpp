// Step 6 of the image pipeline: the skeleton as a graph of nodes joined by pixel paths.
//
// On a minimal 8-connected skeleton (thinning.hpp) every pixel has 0 (isolated), 1 (end),
// 2 (line) or >= 3 (junction) neighbours. Junction pixels that touch each other form one
// junction cluster, i.e. one node, placed at the mean of their pixel centres; every end pixel
// is a node. Each path of line pixels between two nodes is an edge; its points run from the
// first node's position through the centres of its line pixels to the second node's
// position, so all edges at a junction share exactly the node's point. A closed loop of line
// pixels with no node gets one node (of degree 2) at its first pixel in raster order.
// Isolated pixels are counted and dropped. Coordinates are pixel coordinates (centre of
// pixel (c, r) at (c + 0.5, r + 0.5), y down).
#pragma once
#include <cstddef>
#include <map>
#include <vector>

#include "core/vec2.hpp"
#include "raster/image.hpp"

namespace demdfn {

struct SkeletonNode {
  Vec2 position;
  int pixels = 1;          // skeleton pixels in the node (junction cluster size)
  int merged = 1;          // nodes merged into this one (graph_cleanup)
  std::vector<int> edges;  // incident edges; a loop appears twice
  bool alive = true;
  int degree() const { return static_cast<int>(edges.size()); }
};

struct SkeletonEdge {
  int a = -1, b = -1;
  std::vector<Vec2> points;  // points.front() at node a, points.back() at node b
  bool alive = true;
  double length() const;
};

struct SkeletonGraph {
  std::vector<SkeletonNode> nodes;
  std::vector<SkeletonEdge> edges;
  std::size_t isolated_pixels = 0;

  int add_node(Vec2 position, int pixels = 1);
  int add_edge(int a, int b, std::vector<Vec2> points);
  void remove_edge(int e);  // detaches it from its nodes
  int other_end(int e, int node) const { return edges[e].a == node ? edges[e].b : edges[e].a; }

  std::size_t live_nodes() const;
  std::size_t live_edges() const;
  double total_length() const;  // of the live edges
  // Live nodes by degree (1: ends, 3: Y, 4: X, ...).
  std::map<int, std::size_t> degree_histogram() const;
};

// Traces a 0/1 skeleton (non-zero = skeleton) into a graph. The skeleton should be minimal in
// 8-connectivity (thin() makes it so); anything else is still traced, with short detours.
SkeletonGraph trace_skeleton(const Image8& skeleton);

// Length of a polyline.
double polyline_length(const std::vector<Vec2>& points);

}  // namespace demdfn
