// Linear parallel bond in 2D (after Potyondy & Cundall 2004). The normal force is total
// (kn times the change of centre distance, tension positive); shear force and moment are
// incremental, kept as scalars in the bond's rotating frame (n from i to j, t = perp(n)).
// Failure: tension when Fn/A + |M| rbar / I >= sigma_c, shear when |Fs|/A >= c + sigma_n tan(phi)
// with sigma_n = -Fn/A (compression positive). Limits are pre-multiplied by A (BondStore).
#pragma once
#include <cmath>

#include "bonds/bond_store.hpp"

namespace demdfn {

struct ParallelBondForces {
  double fn, fs, moment;
};

inline ParallelBondForces parallel_bond_update(double kn, double ks, double kb, double stretch,
                                               double fs_old, double moment_old, double slide,
                                               double rotation) {
  return {kn * stretch, fs_old + ks * slide, moment_old + kb * rotation};
}

inline BondState parallel_bond_failure(const ParallelBondForces& f, double tension_limit,
                                       double moment_factor, double shear_limit,
                                       double tan_friction) {
  if (f.fn + std::abs(f.moment) * moment_factor >= tension_limit) return BondState::broken_tension;
  const double shear_strength = shear_limit - f.fn * tan_friction;
  if (std::abs(f.fs) >= shear_strength)
    return shear_strength > 0.0 ? BondState::broken_shear : BondState::broken_tension;
  return BondState::intact;
}

}  // namespace demdfn
