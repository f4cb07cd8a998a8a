// Inversion of one coordination map (SPEC section 6): binarised, its cracks extracted (8-connected
// components, or skeleton branches joined through junctions) and matched to the true DFN.
#pragma once
#include <cstddef>

#include "inversion/binarise.hpp"
#include "inversion/crack_matching.hpp"
#include "inversion/skeleton.hpp"
#include "measure/coordination_map.hpp"

namespace demdfn {

struct InversionOptions {
  ThresholdOptions threshold;
  MatchOptions match;
  bool include_cut_windows = false;  // cut windows take part in detection
  std::size_t min_cells = 1;
  LengthEstimator length = LengthEstimator::centres_plus_spacing;
  bool skeleton = false;  // skeleton-based extraction (skeleton.hpp) instead of components
  SkeletonOptions skeleton_options;
};

struct MapInversion {
  Binarisation binary;
  InversionResult result;
  RasterGeometry raster;
};

// Binarises, extracts and matches one map.
MapInversion invert_map(const CoordinationMap& map, const FractureSet& truth,
                        const InversionOptions& options = {});

}  // namespace demdfn
