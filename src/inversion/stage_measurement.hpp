// One stage's state measured at one window size (SPEC sections 5 and 6): the coordination map
// on a grid of windows over the sample, the Mauldon estimates of the true DFN on the same
// windows, and the map's inversion against it. The run's stage measurements
// (output/stage_outputs.hpp), `demdfn measure` and every size of the window sweep
// (window_sweep.hpp) go through this one function, so that what it measures (a statistic over
// window-grid phases, say) reaches all three alike.
#pragma once
#include <optional>
#include <vector>

#include "dfn/mauldon.hpp"
#include "inversion/map_inversion.hpp"
#include "measure/coordination_map.hpp"

namespace demdfn {

// The window grid of one size: R_w, the centre spacing (0: 2 R_w, tangent circles) and the
// margin windows keep from the boundary, all in m (window_layout.hpp).
struct WindowSize {
  double radius = 0.0;
  double spacing = 0.0;
  double margin = 0.0;
};

struct StageMeasurement {
  CoordinationMap map;                    // its layout is the grid measured
  std::vector<MauldonEstimate> mauldon;   // per window; empty without a true DFN
  std::optional<MapInversion> inversion;  // with a true DFN and inversion options
};

// Measures the grid over `sample` with `measurer`'s state and counting rule. With `truth`, the
// Mauldon estimates of its fractures on the windows; with `truth` and `inversion`, the map
// inverted against it.
StageMeasurement measure_stage(const WindowMeasurer& measurer, const Domain& sample,
                               const WindowSize& size, const FractureSet* truth = nullptr,
                               const InversionOptions* inversion = nullptr);

}  // namespace demdfn
