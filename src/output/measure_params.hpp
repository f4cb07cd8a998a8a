// Parameters of the coordination-number measurements made at every measurement stage of a run
// (measure/, inversion/): a coordination map per window size and, when the run has fractures,
// the crack inversion and window sweep against them.
#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

#include "inversion/window_sweep.hpp"
#include "measure/contact_counting.hpp"
#include "measure/coordination.hpp"
#include "measure/window_layout.hpp"

namespace demdfn {

struct MeasureParams {
  std::vector<double> window_ratios;    // R_w / 2R; empty: no measurement
  std::vector<double> map_ratios;       // maps written for these R_w / 2R; empty: window_ratios
  CountRule rule = CountRule::paper();  // which contacts count
  CoordinationForm form = CoordinationForm::itasca;
  double spacing_factor = kDefaultSpacingFactor;  // window spacing / R_w
  // Windows closer than this to the sample boundary (in mean particle diameters) are flagged
  // as cut and kept out of crack detection: boundary disks have fewer contacts.
  double margin = 1.0;
  bool invert = true;  // with fractures: invert each map and sweep the window sizes
  // Crack extraction from the binarised map: 8-connected components, or skeleton branches
  // joined through junctions (for crossed and bent cracks; inversion/skeleton.hpp).
  enum class Extraction { components, skeleton };
  Extraction extraction = Extraction::components;
  double tolerance = kDefaultWindowTolerance;  // optimal-window criterion (docs/coordination.md)
  // Grid phases per window size in the sweep: the error of a size is the mean over K grids
  // shifted by sub-spacing offsets (docs/coordination.md); 1: the centred grid alone.
  std::uint64_t grid_phases = 16;
  // Window centres on a square grid (rows and columns spacing apart) or a hexagonal one.
  enum class Layout { square, hexagonal };
  Layout layout = Layout::square;
  // Crack length: ends from the coordination deficit profile along the crack, or the extent
  // of its cracked windows plus one spacing (the estimator of earlier versions), or the extent
  // alone (inversion/crack_extraction.hpp, crack_ends.hpp).
  enum class LengthEstimator { deficit_profile, extent, centres };
  LengthEstimator length_estimator = LengthEstimator::deficit_profile;

  bool operator==(const MeasureParams&) const = default;
};

std::string_view name_of(MeasureParams::Extraction extraction);
std::string_view name_of(MeasureParams::Layout layout);
std::string_view name_of(MeasureParams::LengthEstimator estimator);

// The window grid of the map of window size `ratio` (R_w / 2R, R the mean radius).
WindowLayoutOptions map_layout(const MeasureParams& params, double ratio, double mean_radius);
// The window sweep the parameters ask for (sizes, grids, inversion and optimum criteria).
SweepOptions sweep_options(const MeasureParams& params, double mean_radius);

}  // namespace demdfn
