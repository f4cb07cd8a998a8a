// Creates the parallel bonds of a packing: one bond between every pair of disks whose gap
// is below a tolerance, with stiffness from the bond config and (optionally scattered)
// strengths.
#pragma once
#include "io/config.hpp"
#include "solver/model.hpp"

namespace demdfn {

// Per-unit-area bond stiffness (Pa/m) of a pair, from either input form.
struct BondStiffness {
  double kn_bar, ks_bar;
};
BondStiffness bond_stiffness(const StiffnessInput& input, double ri, double rj);

// Adds bonds to model.bonds (which must be empty) and builds the incidence table.
void create_bonds(Model& model, const BondConfig& config, double gap_tolerance);

}  // namespace demdfn
