// Step 7 of the image pipeline: cleaning the skeleton graph, repeated until nothing changes:
//   spurs        an edge from an end node (degree 1) to a junction (degree >= 3) shorter than
//                `spur` pixels is removed with its end node, shortest first. Spurs are the
//                side branches thinning grows from bumps on a fracture's edge and from the
//                corners of wide junctions (0 = keep all);
//   junctions    two junctions joined by an edge no longer than the merge distance become
//                one node at their mean position. Thinning splits the crossing of two
//                fractures (an X node) into two Y nodes a fracture width or so apart, more
//                the more acute the crossing; merging restores the X. The merge distance is
//                `junction_merge` pixels, or when that is negative,
//                junction_merge_factor x the local fracture width (twice the distance from
//                each node to the nearest rock pixel, averaged over the two nodes), at least
//                2 px: with the default factor 1.5 crossings down to about 30 degrees are
//                restored;
//   pass-through a node of degree 2 (left by a removed spur) joins its two edges into one.
// Then, with bridge_gap > 0, gaps along fractures are bridged once and the three steps run
// again:
//   gaps         two end nodes at most bridge_gap pixels apart are joined by a straight edge
//                when each end points at the other: the direction in which its branch
//                arrives (the chord over the last `direction_length` pixels) deviates from
//                the gap's direction by at most bridge_angle_deg. Closest pairs first; ends
//                already connected through the graph are not bridged (no new loops). This
//                mends fractures broken by a threshold into aligned pieces, as in hand-made
//                and thresholded fracture maps.
#pragma once
#include <cstddef>
#include <functional>

#include "raster/skeleton_graph.hpp"

namespace demdfn {

struct GraphCleanupOptions {
  double spur = 10.0;                  // px
  double junction_merge = -1.0;        // px; < 0: from the local width
  double junction_merge_factor = 1.5;  // x local width, when junction_merge < 0
  double bridge_gap = 0.0;             // px; 0 = off
  double bridge_angle_deg = 30.0;      // degrees
  double direction_length = 10.0;      // px, for the direction at an end
};

struct GraphCleanupReport {
  std::size_t spurs_removed = 0;
  double spur_length = 0.0;  // px, total removed
  std::size_t junctions_merged = 0;
  std::size_t nodes_dissolved = 0;
  std::size_t short_loops_removed = 0;
  std::size_t gaps_bridged = 0;
  double bridge_length = 0.0;  // px, total length of the added edges
};

void validate(const GraphCleanupOptions& options);  // throws demdfn::Error naming the option

// Local fracture width (px) at a point in pixel coordinates.
using WidthAt = std::function<double(Vec2)>;

std::size_t prune_spurs(SkeletonGraph& g, double max_length, GraphCleanupReport& report);
std::size_t merge_junctions(SkeletonGraph& g, const GraphCleanupOptions& options,
                            const WidthAt& width_at, GraphCleanupReport& report);
std::size_t dissolve_pass_through_nodes(SkeletonGraph& g, GraphCleanupReport& report);
std::size_t bridge_gaps(SkeletonGraph& g, const GraphCleanupOptions& options,
                        GraphCleanupReport& report);

// Unit direction in which the branch along edge `e` arrives at its end at `node`: the chord
// from the point `length` pixels back along the edge to the node.
Vec2 arriving_direction(const SkeletonGraph& g, int e, int node, double length);

// All three, repeated until the graph no longer changes.
GraphCleanupReport cleanup_graph(SkeletonGraph& g, const GraphCleanupOptions& options,
                                 const WidthAt& width_at);

}  // namespace demdfn
