// Parameters of a laboratory test protocol and of its measurement stages (lab_test.hpp).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace demdfn {

// A laboratory test protocol: the platens or grips it adds, its loading and when it stops.
// Kind none: a plain run of the walls and grips given in the config.
struct TestParams {
  enum class Kind { none, tension, compression, brazilian };
  Kind kind = Kind::none;
  // Loading: axial strain rate (1/s) of the sample, shared equally by both platens/grips;
  // or, when platen_velocity is given, that speed for each platen (m/s).
  double strain_rate = 0.5;
  std::optional<double> platen_velocity;
  double platen_friction = 0.0;   // compression and Brazilian platens
  double grip_thickness = 2.0;    // tension: grip band thickness, in mean particle diameters
  bool grip_lateral_free = true;  // tension: grips prescribe only the axial velocity
  std::uint64_t equilibration_steps = 0;  // steps with the platens at rest before loading
  std::uint64_t ramp_steps = 2000;        // loading speed ramped up linearly over these steps
  double max_strain = 0.0;                // stop at this axial strain; 0: no limit
  double post_peak_fraction = 0.0;     // stop when the stress falls below this fraction of the peak
  std::uint64_t record_interval = 20;  // steps between rows of the stress-strain curve
  double fit_from = 0.1, fit_to = 0.5;  // modulus fit range, fractions of the peak stress
  // Loading axis, degrees counter-clockwise from x, in [0, 180): 90 (y, the default) or 0 (x)
  // for a rectangle's faces, any angle for a disc; TOML also "x" or "y".
  double loading_axis_deg = 90.0;

  bool operator==(const TestParams&) const = default;
};

// A measurement stage: the contact state saved (and measured) at a point of the test.
struct StageParams {
  enum class Kind { initial, strain, pre_peak, peak, post_peak, end };
  std::string name;
  Kind kind = Kind::initial;
  double value = 0.0;  // strain for `strain`, fraction of the peak for pre_peak / post_peak

  bool operator==(const StageParams&) const = default;
};

std::string_view name_of(TestParams::Kind kind);
std::string_view name_of(StageParams::Kind kind);

}  // namespace demdfn
