// Inversion of one coordination map (SPEC section 6): binarised, its cracks extracted (8-connected
// components, or skeleton branches joined through junctions), their lengths estimated and
// matched to the true DFN.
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
  // Mean particle radius R (m), for the deficit-profile estimator: the ends of the links a
  // crack removes lie within sqrt(3) R of it on average (crack_ends.hpp). 0: on the line.
  double particle_radius = 0.0;
};

// The raster of a layout's windows (square or hexagonal).
RasterGeometry raster_of(const WindowLayout& layout);

struct MapInversion {
  Binarisation binary;
  InversionResult result;
  RasterGeometry raster;
};

// Binarises, extracts and matches one map. The deficit-profile length estimator measures
// windows along each crack with `measurer` (the one the map was measured with); the others
// read the map alone. Throws demdfn::Error when the estimator needs a measurer and has none,
// or for skeleton extraction on a hexagonal layout.
MapInversion invert_map(const CoordinationMap& map, const FractureSet& truth,
                        const InversionOptions& options = {},
                        const WindowMeasurer* measurer = nullptr);

}  // namespace demdfn
