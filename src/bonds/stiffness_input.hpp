// Stiffness of bonds or contacts as a user gives it: an effective modulus and a ratio
// ("deformability method": kn = E A / L, A = 2 r t, L = r_i + r_j) or the stiffnesses directly.
#pragma once
#include <optional>

namespace demdfn {

struct StiffnessInput {
  // The default of bonds and contacts alike: E = 20 GPa, kn/ks = 2.5 (typical bonded-rock
  // values; SPEC section 7). The one place these numbers are written.
  std::optional<double> modulus = 20e9;         // E_c or E*, Pa
  std::optional<double> stiffness_ratio = 2.5;  // kn/ks
  std::optional<double> normal;                 // bonds: Pa/m (per unit area); contacts: N/m
  std::optional<double> shear;                  // same units as normal

  // Neither form given (what a parser starts from before it reads the keys).
  static StiffnessInput none() { return {std::nullopt, std::nullopt, std::nullopt, std::nullopt}; }

  bool operator==(const StiffnessInput&) const = default;
};

}  // namespace demdfn
