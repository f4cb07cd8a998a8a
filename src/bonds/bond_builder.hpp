// Creates the parallel bonds of a packing: one bond between every pair of disks whose gap
// is below a tolerance, with stiffness from the bond parameters and (optionally scattered)
// strengths.
#pragma once
#include "bonds/bond_params.hpp"
#include "bonds/bond_store.hpp"
#include "particles/particle_store.hpp"

namespace demdfn {

// Per-unit-area bond stiffness (Pa/m) of a pair, from either input form.
struct BondStiffness {
  double kn_bar, ks_bar;
};
BondStiffness bond_stiffness(const StiffnessInput& input, double ri, double rj);

// The bonds of the disks of `particles` (thickness t, m) with the incidence table built.
BondStore create_bonds(const ParticleStore& particles, const BondParams& params,
                       double gap_tolerance, double thickness);

}  // namespace demdfn
