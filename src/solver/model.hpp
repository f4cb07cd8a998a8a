// The DEM model: every store and parameter one time step needs, and the step itself.
// One step (see ARCHITECTURE.md) is a fixed list of stages:
//   rebuild contacts if needed -> bond forces (+failure) -> disk contacts -> wall contacts
//   -> gather per particle -> motion with local damping -> walls move -> bookkeeping.
#pragma once
#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bonds/bond_store.hpp"
#include "contact/contact_list.hpp"
#include "contact/contact_params.hpp"
#include "contact/joint_set.hpp"
#include "contact/state_view.hpp"
#include "contact/wall.hpp"
#include "particles/particle_store.hpp"
#include "solver/kernels/pair_block_windows.hpp"
#include "solver/step_stages.hpp"

namespace demdfn {

// The argument structs of the step's kernels (solver/kernels/step_kernels.hpp).
struct DiskMotion;
struct BondKernel;
struct ContactKernel;
struct GatherKernel;
struct MotionKernel;

struct CrackEvent {
  std::uint64_t step = 0;
  double time = 0.0;
  double x = 0.0, y = 0.0;  // bond mid-point
  std::uint32_t bond = 0;
  BondState mode = BondState::broken_tension;
};

struct Grip {
  std::string name;
  double vx = 0.0, vy = 0.0;
  double force_x = 0.0, force_y = 0.0;  // force the sample exerts on the band's disks, N
  double work_done = 0.0;               // work done by the grip on the sample, J
};

struct EnergyLedger {
  double kinetic = 0.0;
  double bond_strain = 0.0;
  double contact_strain = 0.0;
  double damping_dissipated = 0.0;
  double friction_dissipated = 0.0;
  double bond_break_released = 0.0;  // strain energy of bonds at the moment they broke
  double boundary_work = 0.0;        // done by walls and grips on the sample
  double total_mechanical() const { return kinetic + bond_strain + contact_strain; }
};

class Model {
 public:
  ParticleStore particles;
  BondStore bonds;
  ContactList contacts;
  WallContactList wall_contacts;
  std::vector<Wall> walls;
  std::vector<Grip> grips;
  std::vector<CrackEvent> cracks;
  // Joint pairs (links removed by a fracture) and the fracture plane of each (couple_fractures
  // records it; a pair made joint without one: a smooth joint then takes the centre line of
  // the pair when its contact forms).
  JointSet joints;

  // parameters
  double thickness = 1.0;
  double damping = 0.7;
  double skin = 0.0;  // absolute, m
  double time_step = 0.0;
  double contact_friction = 0.5;
  double joint_friction = 0.5;
  JointLaw joint_law;
  double wall_friction_default = 0.0;
  ContactStiffness contact_stiffness;

  // clock
  std::uint64_t step_count = 0;
  double time = 0.0;

  // Advances n steps.
  void run(std::uint64_t n);
  void step();

  // Derived data (the contact lists, the masks of the per-item constants, the grips' disks)
  // is kept up to date by the model: walls or grips added or removed are noticed at the next
  // step, and the edits below mark what they change. Code that moves disks by hand (not by a
  // step) calls request_rebuild(), so that the lists are found again before the next step.
  void request_rebuild() {
    rebuild_needed_ = true;
    masks_.valid = false;
  }
  // Gives disk k the radius r and the mass m (inertia m r^2 / 2).
  void set_disk(std::size_t k, double r, double m);
  // Makes the pairs of `keys` (any order, repeats allowed) joint pairs and removes the intact
  // bonds `removed` (a fracture crossed their links); returns how many pairs were new.
  std::size_t add_joint_pairs(std::span<const std::int64_t> removed,
                              std::vector<std::uint64_t> keys);
  // Rebuilds contact lists now (called by step() when needed; public for measurements).
  void rebuild_contacts();
  // Computes forces for the current positions without moving anything.
  void compute_forces();
  // Moves disks and walls with the forces in the particle store and advances the clock:
  // step() is compute_forces() then advance(); callers may add external loads in between.
  void advance();

  // Diagnostics, computed on demand with fixed-order sums (thread-count independent).
  EnergyLedger energy() const;
  double unbalanced_force_ratio() const;
  double mean_radius() const;
  // The wall time of each stage of the steps taken while timing is on (solver/step_stages.hpp;
  // off by default: it reads the clock twice a stage).
  void time_stages(bool on) { timing_stages_ = on; }
  const StageTimes& stage_times() const { return stage_times_; }
  void reset_stage_times() { stage_times_ = {}; }

  // Largest |v| dt / r seen in the last step, and the particle it belongs to.
  double last_max_step_ratio() const { return last_max_step_ratio_; }

  // Per-particle accumulated damping work (J); part of the saved state.
  Column<double> damping_work;
  double friction_work_retired = 0.0;  // slip work of contact pairs that left the list
  double bond_break_energy = 0.0;

  std::size_t rebuild_count() const { return rebuild_count_; }
  bool is_joint_pair(std::int32_t a, std::int32_t b) const;
  // The smooth-joint frame of joint pair (a, b) with its key at `index` in joints: the
  // recorded plane, or else the current centre line (faces touching at the touch distance).
  JointPlane joint_plane_of(std::size_t index, std::int32_t a, std::int32_t b, double touch) const;
  // Index of the bond between a and b in any state, -1 when none.
  std::int64_t bond_between(std::int32_t a, std::int32_t b) const;
  // Centre distance below which an unbonded pair touches: r_a + r_b, or the bonded distance
  // of a pair whose (no longer intact) bond was made while the disks overlapped, so that
  // losing a bond releases no energy that the bond did not hold.
  double touch_distance(std::int32_t a, std::int32_t b, std::int64_t bond) const;
  static std::uint64_t pair_key(std::int32_t a, std::int32_t b);

  // The stores as the measurements read them (measure/ and inversion/ take a StateView).
  StateView view() const {
    return {particles, bonds, contacts, wall_contacts, walls, joints.keys(), thickness};
  }
  operator StateView() const { return view(); }

  // Fingerprint of the dynamic state (positions, velocities, bond and contact forces).
  std::uint64_t state_hash() const;

  // Complete state, parameters included, for checkpoints (model_state.cpp): a loaded model
  // continues bit for bit as the saved one would have.
  void save(class BinaryWriter& out) const;
  void load(class BinaryReader& in);

 private:
  void bond_forces();
  void disk_contact_forces();
  DiskMotion disk_motion() const;
  BondKernel bond_kernel_arguments();
  ContactKernel contact_kernel_arguments();
  GatherKernel gather_kernel_arguments();
  MotionKernel motion_kernel_arguments();
  void wall_contact_forces();
  void gather_forces();
  void grip_reactions();
  void move_particles();
  void move_walls();
  void record_breaks();
  // Refuses a loaded state that breaks the model's invariants (model_state.cpp).
  void check_loaded() const;

  // Index masks of the per-item constants (core/uniform_array.hpp): 0 where every bond or
  // contact holds the same bits. Not part of the state: found again after a load or
  // request_rebuild, and those of the contacts (and whether a bond is intact) after a rebuild.
  struct ConstantMasks {
    bool valid = false;
    bool contacts_valid = false;
    bool any_intact_bond = true;  // bonds never become intact again, so none: skip them all
    std::size_t rest, kn, ks, kb, tension, moment_factor, shear;  // bonds
    std::size_t contact_kn, contact_ks, friction, touch;          // disk contacts
    std::size_t radius, inv_mass, inv_inertia;                    // disks
    // The fixed disks of a grip (group a grip index), in particle order, and the number of
    // grips then: grip_reactions sums over them instead of testing every disk.
    std::vector<std::uint32_t> grip_disks;
    std::size_t grips = 0;
  };
  const ConstantMasks& constant_masks();
  ConstantMasks masks_;
  // The windows of the bond loop's blocks for the kernel path in use (pair_block_windows.hpp),
  // built again when the bonds' ends version changes (BondStore::ends_version).
  const PairBlockTable* bond_block_table();
  PairBlockTable bond_blocks_;

  // Adds the time since the last lap to `stage` (one clock reading per stage).
  void lap(StepStage stage);
  bool timing_stages_ = false;
  StageTimes stage_times_;
  std::chrono::steady_clock::time_point lap_start_;

  bool rebuild_needed_ = true;
  std::size_t rebuild_count_ = 0;
  std::size_t walls_listed_ = 0;  // walls when the lists were last built (not saved: derived)
  Column<double> x_ref_, y_ref_;  // positions at the last rebuild
  double max_displacement_ = 0.0;
  double last_max_step_ratio_ = 0.0;
  std::uint64_t broken_this_step_ = 0;
};

}  // namespace demdfn
