// Bytes moved and floating-point operations of the stages of one step of a model, counted
// from the arrays each kernel reads and writes (solver/kernels/step_loops.hpp) and the
// operations of the portable loops, for the roofline table (bench/roofline.cpp).
//
// Bytes: every array a kernel streams, once per step, read and written bytes added as STREAM
// counts them (a written line's fill from memory is not counted, as in the triad it is
// compared with). A disk's centre and velocities are counted once per pair loop (the pairs of
// a disk's neighbourhood find them in cache); a pair's force record once in the gather
// (the second of its two ends finds it in cache). Constants shared by every item
// (core/uniform_array.hpp) cost nothing.
// Flops: additions, subtractions, multiplications, divisions and square roots, one each, as
// the portable loops write them; comparisons, absolute values and selections not counted.
#pragma once
#include <cstddef>

#include "core/instruction_set.hpp"
#include "core/uniform_array.hpp"
#include "solver/kernels/step_kernels.hpp"
#include "solver/model.hpp"

namespace demdfn::bench {

struct Traffic {
  double bytes = 0.0;
  double flops = 0.0;
};

// Operations per item of each loop, counted in step_loops.hpp.
inline constexpr double kBondFlops = 46.0;     // bond_loop, per bond
inline constexpr double kContactFlops = 35.0;  // contact_loop (linear law), per pair
inline constexpr double kGatherFlops = 5.0;    // gather_loop, per CSR entry
inline constexpr double kMotionFlops = 56.0;   // motion_loop, per disk

inline double per_item(std::span<const double> values) {
  return uniform_mask(values) == 0 ? 0.0 : 8.0;
}

inline Traffic bond_traffic(const Model& m) {
  if (m.bonds.intact_count() == 0) return {};
  const auto& B = m.bonds;
  const double bonds = static_cast<double>(B.size()),
               disks = static_cast<double>(m.particles.size());
  // The ends: i and j, or on the block paths the block's table entry instead
  // (solver/kernels/pair_block_windows.hpp); state; fn written; fs and moment read and
  // written; the force record written; the rest length and the constants where they differ
  // between bonds.
  const int lanes = pair_block_lanes(kernel_instruction_set());
  const double ends = reads_block_table(lanes, m.particles.size())
                          ? static_cast<double>(sizeof(PairBlockWindows)) / lanes
                          : 8.0;
  double per_bond = ends + 1.0 + 8.0 + 16.0 + 16.0 + 32.0 + per_item(B.rest_length) +
                    per_item(B.kn) + per_item(B.ks) + per_item(B.kb) + per_item(B.tension_limit) +
                    per_item(B.moment_factor) + per_item(B.shear_limit);
  const double per_disk = 40.0 + per_item(m.particles.radius);  // x, y, vx, vy, omega (+ r)
  return {bonds * per_bond + disks * per_disk, bonds * kBondFlops};
}

inline Traffic contact_traffic(const Model& m) {
  const auto& C = m.contacts;
  if (C.size() == 0) return {};
  const double pairs = static_cast<double>(C.size()),
               disks = static_cast<double>(m.particles.size());
  // i, j; fn written; fs read and written; the force record written; per-pair constants.
  const double per_pair = 8.0 + 8.0 + 16.0 + 32.0 + per_item(C.kn) + per_item(C.ks) +
                          per_item(C.friction) + per_item(C.touch_distance);
  return {pairs * per_pair + disks * 48.0, pairs * kContactFlops};  // x, y, vx, vy, omega, r
}

inline Traffic gather_traffic(const Model& m) {
  const double disks = static_cast<double>(m.particles.size());
  double bytes = disks * 24.0, entries = 0.0;  // fx, fy, torque written
  auto table = [&](std::size_t items, std::size_t table_entries) {
    if (items == 0) return;
    // offsets, entries, each record once
    bytes +=
        disks * 4.0 + static_cast<double>(table_entries) * 4.0 + static_cast<double>(items) * 32.0;
    entries += static_cast<double>(table_entries);
  };
  if (m.bonds.intact_count() > 0) table(m.bonds.size(), m.bonds.incidence.entries.size());
  table(m.contacts.size(), m.contacts.incidence.entries.size());
  return {bytes, entries * kGatherFlops};
}

inline Traffic motion_traffic(const Model& m) {
  const auto& P = m.particles;
  const double disks = static_cast<double>(P.size());
  // Read: x, y, theta, vx, vy, omega, damping work, fx, fy, torque, x and y at the last
  // rebuild, fixed flags; written: x, y, theta, vx, vy, omega, damping work.
  const double per_disk = 12 * 8.0 + 1.0 + 7 * 8.0 + per_item(P.inv_mass) +
                          per_item(P.inv_inertia) + per_item(P.radius);
  return {disks * per_disk, disks * kMotionFlops};
}

}  // namespace demdfn::bench
