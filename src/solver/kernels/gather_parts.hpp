// Pieces shared by the portable force gather (step_loops.hpp) and the AVX2 one
// (gather_avx2.hpp): the prefetch hint (which changes no value) and the wall sums. Internal
// linkage, as everything the kernel translation units compile (step_loops.hpp says why).
#pragma once
#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"

namespace demdfn {
namespace {

// How many particles ahead the gather asks for the force records of their own (side i)
// bonds and contacts: the hardware prefetcher alone left the gather waiting on memory at
// 10^6 disks (10.7 -> 8.0 ms per pass with the hint, 32 ahead; 16 to 256 all helped).
inline constexpr std::size_t kGatherPrefetchAhead = 32;

// Hints the cache to fetch the record of the last pair of particle p + kGatherPrefetchAhead in
// a CSR table (pairs are stored by first disk, so that is a record of the pairs it owns).
// (Forced inline: GCC 12 drops the hint of this function when it inlines it by itself.)
[[gnu::always_inline]] inline void prefetch_pair_records(const std::uint32_t* offsets,
                                                         const std::uint32_t* entries,
                                                         const PairForce* records, std::size_t p,
                                                         std::size_t end) {
  if (p + kGatherPrefetchAhead >= end) return;
  const std::uint32_t next = offsets[p + kGatherPrefetchAhead + 1];
  if (next == 0) return;
  const PairForce* record = records + (entries[next - 1] >> 1);
  __builtin_prefetch(record);
}

// Adds the wall contacts of particle p (entries [offsets[p], offsets[p + 1]) of the wall
// table), in table order, to its sums.
inline void add_wall_forces(const std::uint32_t* offsets, const std::uint32_t* entries,
                            const double* wall_fx, const double* wall_fy, const double* wall_torque,
                            std::size_t p, double& fx, double& fy, double& tq) {
  for (std::uint32_t e = offsets[p]; e < offsets[p + 1]; ++e) {
    const std::uint32_t k = entries[e] >> 1;
    fx += wall_fx[k];
    fy += wall_fy[k];
    tq += wall_torque[k];
  }
}

}  // namespace
}  // namespace demdfn
