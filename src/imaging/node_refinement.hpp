// Step 7b of the image pipeline: moving the skeleton's points from where thinning left them
// to the fractures' centre lines, junctions and tips. A thinned skeleton is a pixel chain off
// the centre line by up to a pixel (Zhang-Suen leans to one side of even-width lines), which
// bends towards the wider region near a junction and stops short of an end:
//   centre     every point of a branch (except within the junction zone below) moves across
//              the branch to the middle of the mask's cross-section there: the mask is sampled
//              along the normal (bilinear, 0.25 px steps) out to where it falls below one half
//              on either side, and the point moves to the midpoint (at most 1.5 px);
//   junctions  at a node of degree >= 3, a straight line is fitted (principal axis) to each
//              branch over `fit_length` pixels starting a little away from the node (1.5 x
//              the local fracture width, at least 2 px), where the skeleton follows the
//              fracture again; the node moves to the least-squares meeting point of these lines and
//              each branch now runs straight from its first fitted point to it. An X node
//              lands on the crossing, a T node on the through-going fracture's centre line.
//              The move is refused when the lines are nearly parallel or the point would lie
//              farther than twice the local width (at least 3 px) from the old node;
//   ends       a free end (degree 1) is extended along its branch's direction to where the
//              mask ends, less the fracture's local half-width: the centre of a rounded tip,
//              where its medial axis ends. The extension is at most 4 x the local width (at
//              least 6 px): Zhang-Suen thinning shortens thin diagonal lines by that much.
#pragma once
#include <cstddef>

#include "imaging/graph_cleanup.hpp"
#include "raster/image.hpp"
#include "raster/skeleton_graph.hpp"

namespace demdfn {

struct NodeRefinementOptions {
  bool centre = true;
  bool junctions = true;
  bool ends = true;
  double fit_length = 15.0;        // px
  double direction_length = 10.0;  // px, for the direction at a free end
};

struct NodeRefinementReport {
  std::size_t points_centred = 0;
  std::size_t junctions_moved = 0;
  std::size_t ends_extended = 0;
  double end_extension = 0.0;  // px, total
};

// `mask` is the cleaned fracture mask the skeleton came from; `width_at` its local width.
NodeRefinementReport refine_nodes(SkeletonGraph& g, const Image8& mask, const WidthAt& width_at,
                                  const NodeRefinementOptions& options);

}  // namespace demdfn
