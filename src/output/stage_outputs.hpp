// The coordination-number measurements of one measurement stage of a run, written into its
// folder (docs/coordination.md): maps/coordination_rw<ratio>.{csv,png,vti} for each map size
// and, with fractures and `invert`, window_sweep.{csv,png,json}. Each size is measured by
// inversion/stage_measurement.hpp's measure_stage.
#pragma once
#include <filesystem>
#include <string>

#include "contact/state_view.hpp"
#include "dfn/fracture.hpp"
#include "output/measure_params.hpp"

namespace demdfn {

// `sample` is the region the windows cover; `fractures` the true DFN (may be empty).
void write_stage_measurements(const std::filesystem::path& dir, const StateView& state,
                              const Domain& sample, const FractureSet& fractures,
                              const MeasureParams& params, const std::string& stage_name);

}  // namespace demdfn
