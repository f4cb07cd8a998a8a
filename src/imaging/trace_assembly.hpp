// Step 8 of the image pipeline: from the cleaned skeleton graph to fracture traces.
//   simplification  every edge (branch between two nodes) is simplified by Douglas-Peucker
//                   with `tolerance` pixels; its end points are the nodes, so branches meeting
//                   at a junction still share the node's point exactly;
//   joining         with `join`, at each junction the branches are paired into through-going
//                   traces: the two branches whose directions leaving the node are closest
//                   to opposite (deviation from a straight continuation at most
//                   `join_angle_deg`) are paired first, then the next two, and so on. A
//                   branch's direction is the chord from the node to its point
//                   `direction_length` pixels along it. An X node thus joins two crossing
//                   traces (the node is an interior vertex of both), a T node continues the
//                   through-going fracture and ends the abutting one at the node. Without
//                   `join`, every branch is a trace.
// The minimum trace length is applied by the pipeline after clipping to the region.
#pragma once
#include <cstddef>
#include <vector>

#include "core/vec2.hpp"
#include "raster/skeleton_graph.hpp"

namespace demdfn {

struct TraceOptions {
  double tolerance = 1.0;  // px, Douglas-Peucker
  bool join = true;
  double join_angle_deg = 30.0;    // degrees
  double direction_length = 10.0;  // px
};

void validate(const TraceOptions& options);  // throws demdfn::Error naming the option

struct Trace {
  std::vector<Vec2> points;             // pixel coordinates
  std::vector<int> edges;               // graph edges, in order
  int first_node = -1, last_node = -1;  // graph nodes at the ends (equal for a closed trace)
  bool closed = false;
  double length() const { return polyline_length(points); }
};

std::vector<Trace> assemble_traces(const SkeletonGraph& g, const TraceOptions& options);

}  // namespace demdfn
