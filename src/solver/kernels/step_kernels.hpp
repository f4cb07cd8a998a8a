// The hot loops of one time step (ARCHITECTURE.md, "One time step"), each a kernel over an
// index range [begin, end) of its items with every array it touches in a struct passed by
// value. Model::step runs them over chunks balanced between the threads
// (core/balanced_ranges.hpp).
//
// Each kernel exists once per instruction set (core/instruction_set.hpp), each compiled in its
// own translation unit with that set's flags: step_kernels.cpp (portable: the plain reading
// of the laws, step_loops.hpp, and the dispatch), step_kernels_avx2.cpp and
// step_kernels_avx512.cpp (intrinsics where they pay, else the portable loops compiled for
// the wider registers). Every path gives the bits of the portable one; tests compare them.
#pragma once
#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "contact/contact_list.hpp"
#include "core/incidence.hpp"
#include "core/instruction_set.hpp"
#include "core/uniform_array.hpp"
#include "solver/kernels/pair_block_windows.hpp"

namespace demdfn {

// The disk centres and velocities that the pair kernels read, and how many disks there are.
struct DiskMotion {
  const double* x;
  const double* y;
  const double* vx;
  const double* vy;
  const double* omega;
  std::int32_t count;
};

struct BondKernel {
  DiskMotion disks;
  UniformArray radius;  // of the disks
  const std::int32_t* i;
  const std::int32_t* j;
  UniformArray rest, kn, ks, kb, tension_limit, moment_factor, shear_limit;
  double dt;
  double tan_friction;
  double* fn;
  double* fs;
  double* moment;
  BondState* state;
  PairForce* force;
  bool stream_forces;  // write `force` past the cache (stream_pair_forces)
  // Where the ends of each block lie (pair_block_windows.hpp), for the path with that many
  // lanes; null, or a table for another path or another disk count: found each step.
  const PairBlockTable* blocks;
};

struct ContactKernel {
  DiskMotion disks;
  const double* radius;
  ContactList* contacts;
  UniformArray kn, ks, friction, touch;
  double dt;
  double tan_dilation;  // smooth joints
  PairForce* force;
  bool stream_forces;  // write `force` past the cache (stream_pair_forces)
};

struct GatherKernel {
  // A table is null when it has no entry (for bonds: no intact bond); it is then not read.
  const Incidence* bonds;
  const PairForce* bond_force;
  const Incidence* contacts;
  const PairForce* contact_force;
  const Incidence* walls;
  const double* wall_fx;
  const double* wall_fy;
  const double* wall_torque;
  double* fx;
  double* fy;
  double* torque;
};

struct MotionKernel {
  double* x;
  double* y;
  double* theta;
  double* vx;
  double* vy;
  double* omega;
  double* damping_work;
  const double* fx;
  const double* fy;
  const double* torque;
  UniformArray inv_mass, inv_inertia, radius;  // shared in a regular packing
  const std::uint8_t* fixed;
  const double* x_ref;
  const double* y_ref;
  double dt;
  double alpha;  // local damping coefficient
};

// The largest squared displacement since the last rebuild and the largest (|v| dt / r)^2.
struct MotionMaxima {
  double displacement2 = 0.0;
  double step_ratio2 = 0.0;
};

// Whether the pair kernels of a model of `disks` disks write their force records with
// non-temporal stores, on the AVX2 and AVX-512 paths (pair_blocks.hpp): that changes where the
// records are, never a value. Once a step's arrays outgrow the cache, a store through the
// cache first reads the record's line from memory, and the gather then reads it again; a
// streamed store writes it without that read (a quarter of the bond loop's memory traffic).
// In a smaller model the gather finds the records in the cache.
bool stream_pair_forces(std::size_t disks);

// The pairs in a block of the bond loop of a path (pair_block_windows.hpp): 4 on AVX2, 8 on
// AVX-512; 0 on the portable path, which has no blocks.
int pair_block_lanes(InstructionSet set);

// Parallel-bond forces and failure (bonds/parallel_bond_law.hpp) of bonds [begin, end).
// A bond that is not intact keeps its (zero) forces, state and force slot. Returns the number
// of bonds that failed.
std::uint64_t bond_kernel(const BondKernel& K, std::size_t begin, std::size_t end,
                          InstructionSet set);

// Disk-disk contact forces of contacts [begin, end): the linear contact law, or with
// smooth_joints, for joint contacts, the smooth-joint law (contact/smooth_joint_law.hpp; that
// variant runs the portable loop on every path).
void contact_kernel(const ContactKernel& K, std::size_t begin, std::size_t end, bool smooth_joints,
                    InstructionSet set);

// Sums the forces of each particle in [begin, end): its bonds', then its contacts', then its
// walls', each in the fixed order of the CSR tables. A bond that is not intact has a zero force
// slot (the bond kernel writes it every evaluation), and adding a zero to a sum that starts at
// +0.0 never changes its bits, so it needs no test.
void gather_kernel(const GatherKernel& K, std::size_t begin, std::size_t end, InstructionSet set);

// PFC local damping and the leapfrog update of particles [begin, end) (ARCHITECTURE.md, step 7).
MotionMaxima motion_kernel(const MotionKernel& K, std::size_t begin, std::size_t end,
                           InstructionSet set);

// The entry points of each path, which the functions above dispatch to (the same contracts).
// The x86-64 paths exist where instruction_set_built says so.
namespace portable {
std::uint64_t bond_kernel(const BondKernel& K, std::size_t begin, std::size_t end);
void contact_kernel(const ContactKernel& K, std::size_t begin, std::size_t end, bool smooth_joints);
void gather_kernel(const GatherKernel& K, std::size_t begin, std::size_t end);
MotionMaxima motion_kernel(const MotionKernel& K, std::size_t begin, std::size_t end);
}  // namespace portable
namespace avx2 {
std::uint64_t bond_kernel(const BondKernel& K, std::size_t begin, std::size_t end);
void contact_kernel(const ContactKernel& K, std::size_t begin, std::size_t end, bool smooth_joints);
void gather_kernel(const GatherKernel& K, std::size_t begin, std::size_t end);
MotionMaxima motion_kernel(const MotionKernel& K, std::size_t begin, std::size_t end);
}  // namespace avx2
namespace avx512 {
std::uint64_t bond_kernel(const BondKernel& K, std::size_t begin, std::size_t end);
void contact_kernel(const ContactKernel& K, std::size_t begin, std::size_t end, bool smooth_joints);
void gather_kernel(const GatherKernel& K, std::size_t begin, std::size_t end);
MotionMaxima motion_kernel(const MotionKernel& K, std::size_t begin, std::size_t end);
}  // namespace avx512

}  // namespace demdfn
