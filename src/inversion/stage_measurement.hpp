// One stage's state measured on one window grid (SPEC sections 5 and 6): the coordination map
// over the sample, the Mauldon estimates of the true DFN on the same windows, and the map's
// inversion against it. The run's stage measurements (output/stage_outputs.hpp),
// `demdfn measure` and every grid of the window sweep (window_sweep.hpp) go through this one
// function, so that what it measures reaches all three alike.
#pragma once
#include <optional>
#include <vector>

#include "dfn/mauldon.hpp"
#include "inversion/map_inversion.hpp"
#include "measure/coordination_map.hpp"

namespace demdfn {

struct StageMeasurement {
  CoordinationMap map;                    // its layout is the grid measured
  std::vector<MauldonEstimate> mauldon;   // per window; empty without a true DFN
  std::optional<MapInversion> inversion;  // with a true DFN and inversion options
};

// What measure_stage() adds to the map. With `truth`, the Mauldon estimates of its fractures on
// the windows (unless `mauldon` is false: the sweep pools them over one grid phase only); with
// `truth` and `inversion`, the map inverted against it (the deficit-profile estimator probes
// the measurer). `content`: what each window keeps (coordination_map.hpp).
struct StageParts {
  const FractureSet* truth = nullptr;
  const InversionOptions* inversion = nullptr;
  MapContent content = MapContent::full;
  bool mauldon = true;
};

// Measures the grid `layout` (R_w, spacing, margin, square or hexagonal centres, grid phase:
// window_layout.hpp) over `sample` with `measurer`'s state and counting rule.
StageMeasurement measure_stage(const WindowMeasurer& measurer, const Domain& sample,
                               const WindowLayoutOptions& layout, const StageParts& parts = {});

}  // namespace demdfn
