// Parameters of the sample and of its packing (SI units): what make_packing builds.
#pragma once
#include <cstdint>
#include <string_view>

namespace demdfn {

// A rectangle W x H with its lower-left corner at the origin, or a disc of diameter D centred
// at (D/2, D/2); t is the out-of-plane thickness that multiplies masses and bond areas.
struct SampleParams {
  enum class Shape { rectangle, disc };
  Shape shape = Shape::rectangle;
  double width = 0.1;      // rectangle, m
  double height = 0.1;     // rectangle, m
  double diameter = 0.1;   // disc, m
  double thickness = 1.0;  // out-of-plane thickness t, m (PFC2D default 1 m)

  bool operator==(const SampleParams&) const = default;
};

struct PackingParams {
  enum class Kind { hexagonal, square, polydisperse };
  Kind kind = Kind::hexagonal;
  double radius = 0.5e-3;      // regular packings: the radius; polydisperse: the mean radius
  double radius_ratio = 1.66;  // polydisperse: r_max / r_min (radii uniform in [r_min, r_max])
  std::uint64_t seed = 1;      // polydisperse placement
  // Bonds are created between particles whose gap is below this fraction of the mean radius.
  double bond_gap_tolerance = 1e-3;

  bool operator==(const PackingParams&) const = default;
};

// The spelling of each value in configurations and outputs.
std::string_view name_of(SampleParams::Shape shape);
std::string_view name_of(PackingParams::Kind kind);

}  // namespace demdfn
