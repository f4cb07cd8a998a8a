// Crack aperture time series: sampling (the CSV and figure: output/aperture_outputs.cpp).
#include "coupling/aperture_series.hpp"

#include <fmt/core.h>

#include "coupling/crack_aperture.hpp"
#include "solver/model.hpp"

namespace demdfn {

bool record_apertures(std::vector<ApertureRow>& rows, const Model& model,
                      const CouplingReport& coupling) {
  if (coupling.fractures.empty()) return false;
  if (!rows.empty() && rows.back().step == model.step_count) return false;
  const ApertureReport rep = measure_apertures(model, coupling);
  for (const FractureAperture& f : rep.fractures)
    rows.push_back({model.step_count, model.time, f.id, static_cast<std::uint64_t>(f.pairs),
                    f.mean_opening, f.max_opening, f.mean_slip, f.max_abs_slip});
  return true;
}

}  // namespace demdfn
