// Skeleton-based extraction for crossed cracks (SPEC section 6, optional):
//   1. the cracked cells are thinned to a one-cell-wide skeleton (Zhang-Suen, 1984, by
//      raster/thinning.hpp's sub-iterations);
//   2. skeleton cells with three or more skeleton neighbours (8-neighbourhood) are junctions;
//      removing them leaves branches (8-connected pieces of the skeleton);
//   3. at each junction (an 8-connected group of junction cells) the two adjacent branches
//      whose orientations differ least are joined through it when they differ by less than
//      `join_angle_deg` (default 25 degrees), then the next pair, and so on, so that two
//      straight cracks crossing in an X come out as two cracks, not four arms;
//   4. each crack (a branch, or joined branches with their junction cells) is described as in
//      crack_extraction.hpp. Branches shorter than `min_cells` are dropped (spurs).
// Bent cracks without a junction stay one crack (no corner splitting).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "inversion/crack_extraction.hpp"

namespace demdfn {

// Zhang-Suen thinning of a map's cells (row 0 the lowest; cells outside the raster count as
// background).
std::vector<std::uint8_t> thin_mask(const std::vector<std::uint8_t>& mask, int nx, int ny);

struct SkeletonOptions {
  double join_angle_deg = 25.0;
  std::size_t min_cells = 2;
  LengthEstimator length = LengthEstimator::centres_plus_spacing;
};

std::vector<ExtractedCrack> skeleton_cracks(const std::vector<std::uint8_t>& cracked,
                                            const RasterGeometry& raster,
                                            const SkeletonOptions& options = {});

}  // namespace demdfn
