// Linear parallel bond in 2D (after Potyondy & Cundall 2004). The normal force is total
// (kn times the change of centre distance, tension positive); shear force and moment are
// incremental, kept as scalars in the bond's rotating frame (n from i to j, t = perp(n)).
// Failure: tension when Fn/A + |M| rbar / I >= sigma_c, shear when |Fs|/A >= c + sigma_n tan(phi)
// with sigma_n = -Fn/A (compression positive).
#pragma once
#include <cmath>

#include "bonds/bond_store.hpp"

namespace demdfn {

struct BondKinematics {
  double nx, ny;        // unit normal from i to j
  double distance;      // centre distance
  double arm_i, arm_j;  // distances from the centres to the bond's mid-plane
  double shear_increment;     // relative tangential displacement of j w.r.t. i this step
  double rotation_increment;  // (omega_j - omega_i) dt
};

struct ParallelBondLaw {
  double tan_friction;

  // Updates the forces of bond k and returns its new state (intact or broken_*).
  static inline void update_forces(BondStore& b, std::size_t k, const BondKinematics& q) {
    b.fn[k] = b.kn[k] * (q.distance - b.rest_length[k]);
    b.fs[k] += b.ks[k] * q.shear_increment;
    b.moment[k] += b.kb[k] * q.rotation_increment;
  }

  inline BondState failure(const BondStore& b, std::size_t k) const {
    const double a = b.area[k];
    const double sigma = b.fn[k] / a + std::abs(b.moment[k]) * b.bond_radius[k] / b.second_moment[k];
    if (sigma >= b.tensile_strength[k]) return BondState::broken_tension;
    const double tau = std::abs(b.fs[k]) / a;
    const double sigma_n = -b.fn[k] / a;
    const double strength = b.cohesion[k] + sigma_n * tan_friction;
    if (tau >= strength) return strength > 0.0 ? BondState::broken_shear : BondState::broken_tension;
    return BondState::intact;
  }
};

}  // namespace demdfn
