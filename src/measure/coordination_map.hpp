// Coordination maps ("coordination cloud charts", SPEC section 5): every window of a layout
// measured on one model state. Its outputs (output/map_outputs.hpp):
//   CSV  x,y,value,members,flag,porosity,sxx,sxy,syy  (+ Mauldon columns when given:
//        mauldon_n,mauldon_m,p21,p20,mauldon_mean_length, NaN for windows not inside the
//        mapped area);
//   PNG  plot::FieldMap (axes in mm, colour bar "coordination number", cut windows as no
//        data, true fractures drawn over it when given);
//   VTI  ImageData with one point per window centre: coordination, members, flag, porosity.
// flag is a bit set: 1 cut by the boundary, 2 undefined value (no member).
#pragma once
#include <string>
#include <vector>

#include "dfn/mauldon.hpp"
#include "measure/window_layout.hpp"

namespace demdfn {

struct CoordinationMap {
  WindowLayout layout;
  std::vector<WindowMeasurement> windows;  // row-major, layout order
  std::vector<std::uint8_t> flags;         // layout flags plus kWindowEmpty

  // Values (NaN where undefined), row-major.
  std::vector<double> values() const;
  // 1 for windows that take part in crack detection: defined and, unless include_cut, not cut.
  std::vector<std::uint8_t> usable(bool include_cut = false) const;
};

// What a map measures per window: everything (values, porosity, stress), or the values and
// members alone (WindowMeasurer::measure_value), as crack detection needs.
enum class MapContent { full, values };

CoordinationMap measure_map(const StateView& model, const WindowLayout& layout,
                            const WindowOptions& options = {});
CoordinationMap measure_map(const WindowMeasurer& measurer, const WindowLayout& layout,
                            MapContent content = MapContent::full);

// Mauldon estimates of the true DFN on the map's windows; windows whose circle is not inside
// `area` get n = m = 0 and NaN estimates.
std::vector<MauldonEstimate> mauldon_on_windows(const FractureSet& truth,
                                                const WindowLayout& layout, const Domain& area);

}  // namespace demdfn
