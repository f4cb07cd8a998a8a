// What the image pipeline measured and decided, for report.json and for tests: image size,
// threshold, foreground fractions, skeleton length, node counts by degree, branch and trace
// counts at each stage, and lengths in pixels and in model units.
#pragma once
#include <cstddef>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/vec2.hpp"
#include "imaging/graph_cleanup.hpp"
#include "imaging/mask_cleaning.hpp"
#include "imaging/node_refinement.hpp"

namespace demdfn {

struct ImageNodeInfo {
  Vec2 pixel;     // pixel coordinates (y down)
  Vec2 position;  // model coordinates
  int degree = 0;
};

struct ImageReport {
  // Input.
  std::string source;
  int width = 0, height = 0, channels = 0, bit_depth = 0;
  bool white_is_zero = false;
  std::size_t pixels = 0;         // width x height
  std::size_t region_pixels = 0;  // pixel centres inside the region
  std::string region;             // description
  // Binarisation and cleaning (fractions are of the region's pixels).
  double threshold = -1.0;  // grey level (fixed or Otsu), -1 for adaptive / none
  std::size_t foreground_pixels = 0;
  double foreground_fraction = 0.0;
  std::size_t cleaned_pixels = 0;
  double cleaned_fraction = 0.0;
  CleanReport clean;
  double mean_width_px = 0.0;  // mean local fracture width along the skeleton
  // Skeleton and graph.
  std::size_t skeleton_pixels = 0;
  double skeleton_length_px = 0.0;  // all branches as traced, before pruning
  std::size_t isolated_pixels = 0;
  std::size_t branches_before_pruning = 0;
  std::size_t branches_after_pruning = 0;
  GraphCleanupReport graph;
  NodeRefinementReport refinement;
  // Nodes of the result inside the region, by degree: the number of its traces that end at
  // (1 each) or pass through (2 each) the node: 1 = I (free end), 3 = Y, 4 = X, ... Points of
  // degree 2 (a trace continuing where a shorter one was dropped, the start of a loop) and
  // trace ends cut by the region boundary are not nodes.
  std::map<int, std::size_t> nodes_by_degree;
  std::vector<ImageNodeInfo> nodes;
  // Traces.
  std::size_t traces_assembled = 0;   // after joining, before clipping
  std::size_t pieces_after_clip = 0;  // pieces inside the region
  std::size_t traces_too_short = 0;   // pieces dropped by the minimum length
  std::size_t traces = 0;             // in the result
  double branch_length_px = 0.0;      // cleaned branches before simplification
  double length_outside_px = 0.0;     // trace length cut off by the region
  double length_too_short_px = 0.0;   // length of dropped short pieces
  double total_length_px = 0.0;       // of the result, pixels
  double total_length = 0.0;          // of the result, model units
  double pixel_size = 1.0;            // model units per pixel
  std::string unit = "px";            // "m" when a scale was given, else "px"
};

nlohmann::json to_json(const ImageReport& report);

}  // namespace demdfn
