// Bond store: the parallel bonds of the intact rock, created once from the packing.
// A bond is never erased: failure flips its state in place (as LAMMPS BPM does), so bond
// indices stay stable for outputs, checkpoints and crack events.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/column.hpp"
#include "core/incidence.hpp"

namespace demdfn {

// Result of one pairwise interaction in one step: force on i (j receives the opposite) and
// the torques on i and j. Stored together so that the per-particle gather reads one line.
struct PairForce {
  double fx = 0.0, fy = 0.0, torque_i = 0.0, torque_j = 0.0;
};

enum class BondState : std::uint8_t {
  intact = 0,
  broken_tension = 1,  // failed on sigma = Fn/A + |M| rbar / I >= sigma_c
  broken_shear = 2,    // failed on tau = |Fs|/A >= c + sigma_n tan(phi)
  removed = 3,         // crossed by a fracture at insertion (a joint pair)
};

const char* to_string(BondState state);

struct BondStore {
  Column<std::int32_t> i, j;
  // geometry and stiffness, fixed at creation
  Column<double> rest_length;                 // centre distance when bonded, m
  Column<double> kn, ks;                      // per-link normal and shear stiffness, N/m
  Column<double> kb;                          // rotational stiffness kn_bar * I, N m / rad
  Column<double> area;                        // A = 2 rbar t, m^2
  Column<double> bond_radius;                 // rbar, m
  Column<double> second_moment;               // I = 2 rbar^3 t / 3, m^4
  Column<double> tensile_strength, cohesion;  // per bond (scatter), Pa
  double tan_friction = 0.0;                  // tan(phi) of the shear envelope
  // Failure limits in force units, derived from the above at creation (hot loop, no division):
  // tension when fn + |M| * moment_factor >= tension_limit; shear when
  // |fs| >= shear_limit - fn * tan_friction.
  Column<double> tension_limit;  // sigma_c * A, N
  Column<double> moment_factor;  // rbar * A / I, 1/m
  Column<double> shear_limit;    // c * A, N
  // state: normal force (tension positive), shear force on i along t, moment on i
  Column<double> fn, fs, moment;
  Column<BondState> state;
  // per-step results of the force stage
  Column<PairForce> force;

  Incidence incidence;

  std::size_t size() const { return i.size(); }
  std::size_t intact_count() const;
  void add(std::int32_t a, std::int32_t b, double rest, double kn_link, double ks_link,
           double kb_link, double area_value, double radius_value, double second_moment_value,
           double sigma_c, double c);
  // Rebuilds the particle -> bond table (after creation, after loading a state, or after
  // changing the ends i, j in place), and so renews ends_version.
  void build_incidence(std::size_t particle_count);
  // Changes whenever the bonds' ends may have changed (add, build_incidence,
  // renew_ends_version), to a number no other change in the process had: tables derived from
  // the ends (the bond loop's block windows, solver/kernels/pair_block_windows.hpp) compare it
  // with the version they were built from.
  std::uint64_t ends_version() const { return ends_version_; }
  // For code that replaces the bonds by other means (Model::load).
  void renew_ends_version();
  // Index of the bond between a and b in any state, -1 when none (needs the incidence).
  std::int64_t bond_between(std::int32_t a, std::int32_t b) const {
    for (std::uint32_t e = incidence.offsets[a]; e < incidence.offsets[a + 1]; ++e) {
      const std::uint32_t k = incidence.entries[e] >> 1;
      if (i[k] == b || j[k] == b) return k;
    }
    return -1;
  }
  // Centre distance below which the unbonded pair (a, b), radii summing to `radius_sum`,
  // touches: the sum, or the bonded distance of a pair whose (no longer intact) bond `bond`
  // was made while the disks overlapped, so that losing a bond releases no energy that the
  // bond did not hold.
  double touch_distance(double radius_sum, std::int64_t bond) const {
    return bond >= 0 ? std::min(radius_sum, rest_length[bond]) : radius_sum;
  }

 private:
  std::uint64_t ends_version_ = 0;
};

}  // namespace demdfn
