// Coordination maps: measurement over a layout (the writers: output/map_outputs.cpp).
#include "measure/coordination_map.hpp"

#include <cmath>
#include <limits>

namespace demdfn {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> CoordinationMap::values() const {
  std::vector<double> v(windows.size());
  for (std::size_t k = 0; k < windows.size(); ++k)
    v[k] = windows[k].defined ? windows[k].value : kNaN;
  return v;
}

std::vector<std::uint8_t> CoordinationMap::usable(bool include_cut) const {
  std::vector<std::uint8_t> u(windows.size(), 0);
  for (std::size_t k = 0; k < windows.size(); ++k)
    u[k] = !(flags[k] & kWindowEmpty) && (include_cut || !(flags[k] & kWindowCut));
  return u;
}

CoordinationMap measure_map(const WindowMeasurer& measurer, const WindowLayout& layout,
                            MapContent content) {
  CoordinationMap map;
  map.layout = layout;
  map.windows.resize(layout.size());
  map.flags = layout.flags;
  for (std::size_t k = 0; k < layout.size(); ++k) {
    map.windows[k] = content == MapContent::full ? measurer.measure(layout.circle(k))
                                                 : measurer.measure_value(layout.circle(k));
    if (!map.windows[k].defined) map.flags[k] |= kWindowEmpty;
  }
  return map;
}

CoordinationMap measure_map(const StateView& model, const WindowLayout& layout,
                            const WindowOptions& options) {
  const WindowMeasurer measurer(model, options);
  return measure_map(measurer, layout);
}

std::vector<MauldonEstimate> mauldon_on_windows(const FractureSet& truth,
                                                const WindowLayout& layout, const Domain& area) {
  std::vector<MauldonEstimate> out(layout.size());
  // The circles inside the area are estimated in one call, so that the traces' segment index
  // is built once per layout rather than once per window.
  std::vector<MauldonCircle> inside;
  std::vector<std::size_t> slot;
  for (std::size_t k = 0; k < layout.size(); ++k) {
    const MauldonCircle c{layout.centre(k), layout.radius};
    if (area.contains_disc(c.centre, c.radius)) {
      inside.push_back(c);
      slot.push_back(k);
    } else {
      out[k].circle = c;
      out[k].p21 = out[k].p20 = out[k].mean_length = kNaN;
    }
  }
  const std::vector<MauldonEstimate> estimates = mauldon_estimates(truth, inside, area);
  for (std::size_t q = 0; q < slot.size(); ++q) out[slot[q]] = estimates[q];
  return out;
}

}  // namespace demdfn
