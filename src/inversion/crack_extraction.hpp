// Crack extraction from a binarised map (SPEC section 6): one crack per 8-connected
// component of cracked cells.
//   centroid     mean of the cell centres;
//   orientation  principal axis of the cell centres (eigenvector of the largest eigenvalue of
//                their covariance), axial angle in [0, 180) degrees counter-clockwise from x;
//                a component without spread (one cell) gets 0;
//   length       extent of the cell centres along the principal axis, plus one spacing
//                (LengthEstimator::centres_plus_spacing, the default for coordination
//                maps: half a cell at each end, "including the pixel size"; a run of n cells
//                along x has length n * spacing), or the extent alone
//                (LengthEstimator::centres: unbiased for a thin raster of a segment whose
//                end points fall anywhere in their cells);
//   area         number of cells * spacing^2.
#pragma once
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "core/vec2.hpp"
#include "raster/components.hpp"

namespace demdfn {

struct ExtractedCrack {
  std::size_t index = 0;           // component label
  std::vector<std::size_t> cells;  // row-major cell indices
  double length = 0.0;             // m
  double angle_deg = 0.0;
  Vec2 centroid;
  Vec2 end_a, end_b;  // centroid -+ length / 2 along the axis
  double area = 0.0;  // m^2
};

// centres_plus_spacing and centres are computed from the cells alone; deficit_profile starts
// from centres_plus_spacing and re-estimates the ends from the windows' coordination deficits
// (crack_ends.hpp, applied by invert_map, which has the map).
enum class LengthEstimator { centres_plus_spacing, centres, deficit_profile };
const char* to_string(LengthEstimator estimator);
std::optional<LengthEstimator> length_estimator_from_name(std::string_view name);

ExtractedCrack describe_component(
    const std::vector<std::size_t>& cells, const RasterGeometry& raster, std::size_t index = 0,
    LengthEstimator estimator = LengthEstimator::centres_plus_spacing);
// Labels `cracked` and describes every component; components smaller than min_cells are
// dropped (default 1: none dropped).
std::vector<ExtractedCrack> extract_cracks(
    const std::vector<std::uint8_t>& cracked, const RasterGeometry& raster,
    std::size_t min_cells = 1, LengthEstimator estimator = LengthEstimator::centres_plus_spacing);

}  // namespace demdfn
