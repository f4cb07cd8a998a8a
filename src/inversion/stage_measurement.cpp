#include "inversion/stage_measurement.hpp"

namespace demdfn {

StageMeasurement measure_stage(const WindowMeasurer& measurer, const Domain& sample,
                               const WindowLayoutOptions& layout_options, const StageParts& parts) {
  StageMeasurement m;
  const WindowLayout layout = grid_layout(sample, layout_options);
  m.map = measure_map(measurer, layout, parts.content);
  if (parts.truth == nullptr) return m;
  if (parts.mauldon) m.mauldon = mauldon_on_windows(*parts.truth, layout, sample);
  if (parts.inversion != nullptr)
    m.inversion = invert_map(m.map, *parts.truth, *parts.inversion, &measurer);
  return m;
}

}  // namespace demdfn
