#include "inversion/stage_measurement.hpp"

namespace demdfn {

StageMeasurement measure_stage(const WindowMeasurer& measurer, const Domain& sample,
                               const WindowSize& size, const FractureSet* truth,
                               const InversionOptions* inversion) {
  StageMeasurement m;
  const WindowLayout layout = grid_layout(sample, {size.radius, size.spacing, size.margin});
  m.map = measure_map(measurer, layout);
  if (truth == nullptr) return m;
  m.mauldon = mauldon_on_windows(*truth, layout, sample);
  if (inversion != nullptr) m.inversion = invert_map(m.map, *truth, *inversion);
  return m;
}

}  // namespace demdfn
