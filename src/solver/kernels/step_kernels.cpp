// The portable path of the step's kernels (compiled for the build's baseline instruction set)
// and the dispatch to the path chosen at run time (core/instruction_set.hpp).
#include "solver/kernels/step_kernels.hpp"

#include "core/error.hpp"
#include "solver/kernels/step_loops.hpp"

namespace demdfn {

namespace portable {

std::uint64_t bond_kernel(const BondKernel& K, std::size_t begin, std::size_t end) {
  if (begin >= end) return 0;
  return with_bond_constants(
      K, [&](auto constants, auto rest) { return bond_loop(K, constants, rest, begin, end); });
}

void contact_kernel(const ContactKernel& K, std::size_t begin, std::size_t end,
                    bool smooth_joints) {
  if (smooth_joints)
    contact_loop<true>(K, begin, end);
  else
    contact_loop<false>(K, begin, end);
}

void gather_kernel(const GatherKernel& K, std::size_t begin, std::size_t end) {
  gather_loop(K, begin, end);
}

MotionMaxima motion_kernel(const MotionKernel& K, std::size_t begin, std::size_t end) {
  return portable_motion_kernel(K, begin, end);
}

}  // namespace portable

namespace {

// Bonded lattices, one thread, records streamed against stored through the cache (median of
// 3 paired rounds, bench/results/paired_streamed_records.summary.txt): unchanged up to 72,000
// disks, where nothing streams; 0.83x the CPU time per step at 141,000 disks on AVX-512,
// 0.85x at 288,000, 0.93x at 1.15 x 10^6 (AVX2: 1.00x, 0.95x, 0.94x; its bond loop is bound
// by its instructions more than by memory). Streamed at 26,000 and 72,000 disks (with a switch
// made for the test), the step took 1.06-1.10x the time on either path: there the gather
// finds the records in the cache.
inline constexpr std::size_t kStreamPairForcesFrom = 100000;  // disks

// The x86-64 paths are compiled only into x86-64 builds (instruction_set_built).
[[noreturn]] void not_built(InstructionSet set) {
  throw Error(std::string("step kernels: the ") + name_of(set) + " path is not in this build");
}

}  // namespace

bool stream_pair_forces(std::size_t disks) {
  return disks >= kStreamPairForcesFrom;
}

int pair_block_lanes(InstructionSet set) {
  switch (set) {
    case InstructionSet::avx512:
      return 8;
    case InstructionSet::avx2:
      return 4;
    default:
      return 0;
  }
}

std::uint64_t bond_kernel(const BondKernel& K, std::size_t begin, std::size_t end,
                          InstructionSet set) {
  switch (set) {
#ifdef DEMDFN_X86_KERNELS
    case InstructionSet::avx512:
      return avx512::bond_kernel(K, begin, end);
    case InstructionSet::avx2:
      return avx2::bond_kernel(K, begin, end);
#endif
    case InstructionSet::portable:
      return portable::bond_kernel(K, begin, end);
    default:
      not_built(set);
  }
}

void contact_kernel(const ContactKernel& K, std::size_t begin, std::size_t end, bool smooth_joints,
                    InstructionSet set) {
  switch (set) {
#ifdef DEMDFN_X86_KERNELS
    case InstructionSet::avx512:
      return avx512::contact_kernel(K, begin, end, smooth_joints);
    case InstructionSet::avx2:
      return avx2::contact_kernel(K, begin, end, smooth_joints);
#endif
    case InstructionSet::portable:
      return portable::contact_kernel(K, begin, end, smooth_joints);
    default:
      not_built(set);
  }
}

void gather_kernel(const GatherKernel& K, std::size_t begin, std::size_t end, InstructionSet set) {
  switch (set) {
#ifdef DEMDFN_X86_KERNELS
    case InstructionSet::avx512:
      return avx512::gather_kernel(K, begin, end);
    case InstructionSet::avx2:
      return avx2::gather_kernel(K, begin, end);
#endif
    case InstructionSet::portable:
      return portable::gather_kernel(K, begin, end);
    default:
      not_built(set);
  }
}

MotionMaxima motion_kernel(const MotionKernel& K, std::size_t begin, std::size_t end,
                           InstructionSet set) {
  switch (set) {
#ifdef DEMDFN_X86_KERNELS
    case InstructionSet::avx512:
      return avx512::motion_kernel(K, begin, end);
    case InstructionSet::avx2:
      return avx2::motion_kernel(K, begin, end);
#endif
    case InstructionSet::portable:
      return portable::motion_kernel(K, begin, end);
    default:
      not_built(set);
  }
}

}  // namespace demdfn
