// Building blocks of the kernels written with AVX2 intrinsics (bond_loop_avx2.hpp,
// contact_loop_avx2.hpp): a block is 4 consecutive pairs (bonds or contacts), one per lane of
// a 256-bit register. They follow the AVX-512 blocks (pair_blocks_avx512.hpp) with what AVX2
// has: lane masks are vectors of all-ones or zero lanes, selections are blends and ANDs.
//
// Pairs are stored by their first disk, so each end's 4 indices fall in one or two windows
// of 4 consecutive disks: plain loads and a permute give the values a gather would (AVX2's
// gather is slow on most AMD cores). A block whose ends do not fit falls back to a gather.
// Only step_kernels_avx2.cpp, compiled for x86-64-v3, includes it; internal linkage as in
// step_loops.hpp.
#pragma once
#if !defined(__AVX2__)
#error "compile the AVX2 kernels with -march=x86-64-v3"
#endif
#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "bonds/bond_store.hpp"
#include "core/uniform_array.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

// Where the 4 ends of a block lie, as LaneFetch of pair_blocks_avx512.hpp: in one or two
// windows of 4 consecutive disks (the first starts at lane 0's disk, the second at the first
// lane outside it), or neither (windows() 0: the block is read with gathers).
class EndWindows4 {
 public:
  // The 4 indices at `ends`; disk_count >= 4, so that both windows lie inside the arrays.
  EndWindows4(const std::int32_t* ends, std::int32_t disk_count)
      : index(_mm_loadu_si128(reinterpret_cast<const __m128i*>(ends))) {
    const std::int32_t last_start = disk_count - 4;
    first = std::min(ends[0], last_start);
    __m256d first_mask;
    const int first_lanes = window_lanes(first, first_position, first_mask);
    if (first_lanes == 0xF) {
      windows = 1;
      return;
    }
    second = std::min(ends[__builtin_ctz(~static_cast<unsigned>(first_lanes) & 0xFu)], last_start);
    const int second_lanes = window_lanes(second, second_position, second_mask);
    windows = (first_lanes | second_lanes) == 0xF ? 2 : 0;
  }

  __m128i index;
  __m256i first_position{}, second_position{};  // lane -> position in its window
  __m256d second_mask{};                        // lanes read from the second window
  std::int32_t first = 0, second = 0;           // windows' first disks
  int windows = 0;

 private:
  // The lanes whose index lies in [start, start + 4), as bits and as a lane mask, and each
  // lane's position there (as the pair of 32-bit halves that _mm256_permutevar8x32_ps takes).
  int window_lanes(std::int32_t start, __m256i& position, __m256d& mask) const {
    const __m128i offset = _mm_sub_epi32(index, _mm_set1_epi32(start));
    // 0 <= offset < 4 as unsigned numbers: offset is its own minimum with 3.
    const __m128i inside = _mm_cmpeq_epi32(offset, _mm_min_epu32(offset, _mm_set1_epi32(3)));
    const __m256i twice = _mm256_slli_epi64(_mm256_cvtepu32_epi64(offset), 1);
    position = _mm256_or_si256(
        twice, _mm256_slli_epi64(_mm256_add_epi64(twice, _mm256_set1_epi64x(1)), 32));
    mask = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(inside));
    return _mm_movemask_ps(_mm_castsi128_ps(inside));
  }
};

// The double at position[l] of v in lane l.
inline __m256d permute4(__m256d v, __m256i position) {
  return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), position));
}

// Reads values[index[l]] for the 4 lanes of a block, in the three ways EndWindows4 allows. The
// block's code is compiled for each pair of ways (with_end_fetches), so that reading a field
// is one load and a permute, or two and a blend, without a branch.
class OneWindow4 {
 public:
  explicit OneWindow4(const EndWindows4& w) : first_(w.first), position_(w.first_position) {}
  __m256d operator()(const double* values) const {
    return permute4(_mm256_loadu_pd(values + first_), position_);
  }

 private:
  std::int32_t first_;
  __m256i position_;
};

class TwoWindows4 {
 public:
  explicit TwoWindows4(const EndWindows4& w)
      : first_(w.first),
        second_(w.second),
        first_position_(w.first_position),
        second_position_(w.second_position),
        second_mask_(w.second_mask) {}
  __m256d operator()(const double* values) const {
    return _mm256_blendv_pd(permute4(_mm256_loadu_pd(values + first_), first_position_),
                            permute4(_mm256_loadu_pd(values + second_), second_position_),
                            second_mask_);
  }

 private:
  std::int32_t first_, second_;
  __m256i first_position_, second_position_;
  __m256d second_mask_;
};

class GatherFetch4 {
 public:
  explicit GatherFetch4(const EndWindows4& w) : index_(w.index) {}
  __m256d operator()(const double* values) const { return _mm256_i32gather_pd(values, index_, 8); }

 private:
  __m128i index_;
};

// Constants of 4 bonds or of their end disks: one value in a register, or read per item.
inline __m256d bond_values4(double value, std::size_t) {
  return _mm256_set1_pd(value);
}
inline __m256d bond_values4(const double* values, std::size_t k) {
  return _mm256_loadu_pd(values + k);
}
template <class Fetch>
__m256d disk_values4(double value, const Fetch&) {
  return _mm256_set1_pd(value);
}
template <class Fetch>
__m256d disk_values4(const double* values, const Fetch& fetch) {
  return fetch(values);
}

// Runs block(a, b) with the fetches of both ends of the pairs at i and j: windows where they
// fit (in a packing the first ends mostly fit one, the second ends two), else gathers.
template <class Block>
void with_end_fetches(const std::int32_t* i, const std::int32_t* j, std::int32_t disk_count,
                      Block block) {
  const EndWindows4 a(i, disk_count), b(j, disk_count);
  if (a.windows == 1 && b.windows == 2) return block(OneWindow4(a), TwoWindows4(b));
  if (a.windows == 1 && b.windows == 1) return block(OneWindow4(a), OneWindow4(b));
  if (a.windows == 2 && b.windows == 2) return block(TwoWindows4(a), TwoWindows4(b));
  if (a.windows == 2 && b.windows == 1) return block(TwoWindows4(a), OneWindow4(b));
  block(GatherFetch4(a), GatherFetch4(b));
}

// A per-pair constant of the pairs k..k+3 that may be shared by all (mask 0).
inline __m256d uniform_values4(const UniformArray& values, std::size_t k) {
  return values.mask == 0 ? _mm256_set1_pd(values.data[0]) : _mm256_loadu_pd(values.data + k);
}

// Writes the forces of pairs k..k+3 as their 4 PairForce records {fx, fy, torque_i, torque_j}
// (a 4 x 4 transpose).
inline void store_pair_forces4(PairForce* out, __m256d fx, __m256d fy, __m256d ti, __m256d tj) {
  const __m256d f_even = _mm256_unpacklo_pd(fx, fy);  // fx0 fy0 fx2 fy2
  const __m256d f_odd = _mm256_unpackhi_pd(fx, fy);   // fx1 fy1 fx3 fy3
  const __m256d t_even = _mm256_unpacklo_pd(ti, tj);
  const __m256d t_odd = _mm256_unpackhi_pd(ti, tj);
  double* o = reinterpret_cast<double*>(out);
  _mm256_storeu_pd(o, _mm256_permute2f128_pd(f_even, t_even, 0x20));
  _mm256_storeu_pd(o + 4, _mm256_permute2f128_pd(f_odd, t_odd, 0x20));
  _mm256_storeu_pd(o + 8, _mm256_permute2f128_pd(f_even, t_even, 0x31));
  _mm256_storeu_pd(o + 12, _mm256_permute2f128_pd(f_odd, t_odd, 0x31));
}

// The lanes whose state byte (4 consecutive bytes at `bytes`) equals `value`, as a lane mask.
inline __m256d lanes_equal4(const std::uint8_t* bytes, std::uint8_t value) {
  std::int32_t four;
  std::memcpy(&four, bytes, sizeof four);
  const __m256i b = _mm256_cvtepu8_epi64(_mm_cvtsi32_si128(four));
  return _mm256_castsi256_pd(_mm256_cmpeq_epi64(b, _mm256_set1_epi64x(value)));
}

inline __m256d abs4(__m256d v) {
  return _mm256_andnot_pd(_mm256_set1_pd(-0.0), v);
}

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
