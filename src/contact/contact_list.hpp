// Unbonded disk-disk contacts: a Verlet list of candidate pairs (centre distance below
// r_i + r_j + skin, no intact bond between them) with the shear-force history of each pair.
// The list is rebuilt only when something moved more than half the skin or a bond broke;
// history is carried over by merging the old and new lists, both sorted by (i, j).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bonds/bond_store.hpp"
#include "core/column.hpp"
#include "core/incidence.hpp"

namespace demdfn {

enum class ContactKind : std::uint8_t {
  regular = 0,  // counted by the default coordination number
  joint = 1,    // pair whose link was removed by a fracture (frictional or smooth-joint law)
};

// The plane of a joint pair's smooth joint (contact/smooth_joint_law.hpp): the unit normal
// (nx, ny) pointing from disk i to disk j (i < j), and the normal distance (x_j - x_i) . n at
// which the two faces touch. nx = ny = 0: none recorded.
struct JointPlane {
  double nx = 0.0, ny = 0.0;
  double touch = 0.0;
  bool recorded() const { return nx != 0.0 || ny != 0.0; }
};

struct ContactList {
  Column<std::int32_t> i, j;
  Column<ContactKind> kind;
  Column<double> kn, ks, friction;  // per pair, fixed for the life of the pair
  // Centre distance below which the pair touches: r_i + r_j, or the bonded distance of a
  // pair that was bonded while overlapping.
  Column<double> touch_distance;
  Column<double> fs;         // shear force on i along t (history)
  Column<double> fn;         // normal force (compression positive), 0 when apart
  Column<double> slip_work;  // friction work dissipated by this pair, J
  // Smooth-joint contacts only (zero otherwise): the joint plane, fixed for the life of the pair
  // and carried over by the history merge, and the dilation from slip (history).
  Column<double> joint_nx, joint_ny, joint_touch;
  Column<double> dilation;
  Column<PairForce> force;  // per-step results
  Incidence incidence;

  std::size_t size() const { return i.size(); }
  std::size_t touching_count() const;
  void clear();
  void push(std::int32_t a, std::int32_t b, ContactKind k, double kn_pair, double ks_pair,
            double mu, double touch, const JointPlane& plane = {});
};

}  // namespace demdfn
