// The force gather (gather_loop of step_loops.hpp) with AVX2 intrinsics, for the AVX2 and
// AVX-512 paths (step_kernels_avx2.cpp, step_kernels_avx512.cpp).
//
// Why: the portable loop adds each pair's record to three scalar sums with a sign and a select
// per entry. Here a particle's sums live in one 4-wide register [fx, fy, torque, -]: per entry
// one 32-byte load of the record {fx, fy, torque_i, torque_j} and one add (PairSums::add). The
// common case of a lattice (6 bonds, no contacts, no walls) runs without a loop.
//
// The sums are formed in the same order with the same operations (x + (-1 * y) is x - y), so
// every result has the same bits as the portable loop; a test compares the two.
#pragma once
#if !defined(__AVX2__)
#error "compile the AVX2 kernels with -march=x86-64-v3 or above"
#endif
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "core/incidence.hpp"
#include "solver/kernels/gather_parts.hpp"

namespace demdfn {
namespace {

class PairSums {
 public:
  // Side i adds its record {fx, fy, torque_i, torque_j} as it is (lane 3 is never read, and
  // 1 * x is x, so this is the portable sum); side j adds {-fx, -fy, torque_j}: one in-lane
  // permute and a multiplication by -1 or 1 (exact). Which side is a branch, and predicted:
  // a lattice disk's entries come in the same order of sides (those of lower pairs first).
  __m256d add(__m256d sums, const PairForce* records, std::uint32_t entry) const {
    const __m256d r = _mm256_loadu_pd(&records[entry >> 1].fx);
    if ((entry & 1u) == 0) return _mm256_add_pd(sums, r);
    return _mm256_add_pd(sums, _mm256_mul_pd(_mm256_permute_pd(r, 0b1110), side_j_sign_));
  }
  // Entries [first, last) of a CSR table, in order.
  __m256d add_range(__m256d sums, const PairForce* records, const std::uint32_t* entries,
                    std::uint32_t first, std::uint32_t last) const {
    for (std::uint32_t e = first; e < last; ++e) sums = add(sums, records, entries[e]);
    return sums;
  }
  template <int Count>
  __m256d add_fixed(__m256d sums, const PairForce* records, const std::uint32_t* entries) const {
#pragma GCC unroll 8
    for (int e = 0; e < Count; ++e) sums = add(sums, records, entries[e]);
    return sums;
  }

 private:
  const __m256d side_j_sign_ = _mm256_setr_pd(-1.0, -1.0, 1.0, 1.0);
};

// Same contract and bits as gather_loop.
template <class Kernel>
void gather_avx2(const Kernel& K, std::size_t begin, std::size_t end) {
  const std::uint32_t* b_off = K.bonds ? K.bonds->offsets.data() : nullptr;
  const std::uint32_t* b_ent = K.bonds ? K.bonds->entries.data() : nullptr;
  const std::uint32_t* c_off = K.contacts ? K.contacts->offsets.data() : nullptr;
  const std::uint32_t* c_ent = K.contacts ? K.contacts->entries.data() : nullptr;
  const std::uint32_t* w_off = K.walls ? K.walls->offsets.data() : nullptr;
  const std::uint32_t* w_ent = K.walls ? K.walls->entries.data() : nullptr;
  const PairSums S;
  for (std::size_t p = begin; p < end; ++p) {
    __m256d sums = _mm256_setzero_pd();
    if (b_off) {
      prefetch_pair_records(b_off, b_ent, K.bond_force, p, end);
      const std::uint32_t first = b_off[p], count = b_off[p + 1] - first;
      if (count == 6)
        sums = S.add_fixed<6>(sums, K.bond_force, b_ent + first);
      else
        sums = S.add_range(sums, K.bond_force, b_ent, first, first + count);
    }
    if (c_off) {
      prefetch_pair_records(c_off, c_ent, K.contact_force, p, end);
      if (c_off[p] != c_off[p + 1])
        sums = S.add_range(sums, K.contact_force, c_ent, c_off[p], c_off[p + 1]);
    }
    const __m128d low = _mm256_castpd256_pd128(sums);
    double fx = _mm_cvtsd_f64(low);
    double fy = _mm_cvtsd_f64(_mm_unpackhi_pd(low, low));
    double tq = _mm_cvtsd_f64(_mm256_extractf128_pd(sums, 1));
    if (w_off) add_wall_forces(w_off, w_ent, K.wall_fx, K.wall_fy, K.wall_torque, p, fx, fy, tq);
    K.fx[p] = fx;
    K.fy[p] = fy;
    K.torque[p] = tq;
  }
}

}  // namespace
}  // namespace demdfn
