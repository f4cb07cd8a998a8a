// Parameters of the parallel bonds created between the disks of a packing.
#pragma once
#include <cstdint>
#include <string_view>

#include "bonds/stiffness_input.hpp"

namespace demdfn {

struct BondParams {
  bool enabled = true;
  StiffnessInput stiffness;         // default: E_c = 20 GPa, kn/ks = 2.5
  double tensile_strength = 20e6;   // sigma_c, Pa
  double cohesion = 40e6;           // c, Pa
  double friction_angle_deg = 0.0;  // phi of the shear strength envelope, degrees
  double radius_multiplier = 1.0;   // lambda: bond radius = lambda * min(r_i, r_j)
  enum class Scatter { none, weibull, normal };
  Scatter strength_scatter = Scatter::none;
  double weibull_modulus = 10.0;          // shape of the Weibull scatter (mean kept)
  double coefficient_of_variation = 0.1;  // normal scatter: sd / mean (truncated at 0)
  std::uint64_t scatter_seed = 1;

  bool operator==(const BondParams&) const = default;
};

std::string_view name_of(BondParams::Scatter scatter);

}  // namespace demdfn
