// Crack aperture per fracture as a time series during a run (fracture_apertures.csv, long
// format: one row per sampled step and fracture). Each sample is measure_apertures() of the
// model at that step; the rows are kept in memory, saved in checkpoints and written whole
// (output/aperture_outputs.hpp), so a stopped and resumed run has every row exactly once.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "coupling/fracture_coupling.hpp"

namespace demdfn {

class Model;

struct ApertureRow {
  std::uint64_t step = 0;
  double time = 0.0;  // s
  std::int64_t fracture_id = 0;
  std::uint64_t pairs = 0;                       // joint pairs of the fracture
  double mean_opening = 0.0, max_opening = 0.0;  // m
  double mean_slip = 0.0, max_abs_slip = 0.0;    // m
};

// Appends one row per fracture of `coupling` for the model's current state, unless the last
// row is already of this step. Returns whether rows were added.
bool record_apertures(std::vector<ApertureRow>& rows, const Model& model,
                      const CouplingReport& coupling);

}  // namespace demdfn
