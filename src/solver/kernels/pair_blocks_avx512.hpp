// Building blocks of the kernels written with AVX-512 intrinsics (bond_loop_avx512.hpp,
// contact_loop_avx512.hpp): a block is 8 consecutive pairs (bonds or contacts), one per lane.
// Only step_kernels_avx512.cpp, compiled for x86-64-v4, includes it; internal linkage as in
// step_loops.hpp.
//
// Pairs are stored in the order of their first disk, and in a packing the 8 pairs of a block
// join a few nearby disks to a few others, so each end's indices fall in one or two windows
// of 8 consecutive disks: two plain loads and permutes give the same values as a gather,
// which on current x86 cores costs several times a load. A block whose indices do not fit
// falls back to gathers.
#pragma once
#if !defined(__AVX512F__) || !defined(__AVX512VL__) || !defined(__AVX512BW__)
#error "compile the AVX-512 kernels with -march=x86-64-v4"
#endif
#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "core/uniform_array.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

// Where the 8 ends of a block lie: in one or two windows of 8 consecutive disks, or neither
// (windows 0: the block is read with gathers). The first window starts at lane 0's disk, the
// second at the first lane outside it: for pairs sorted by their first disk that is where each
// cluster of ends begins, and finding the windows this way costs a few scalar operations where
// reductions cost as much as the pair law itself.
class EndWindows {
 public:
  // The 8 indices at `ends`; disk_count >= 8, so that both windows lie inside the arrays.
  EndWindows(const std::int32_t* ends, std::int32_t disk_count)
      : index(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(ends))) {
    const std::int32_t last_start = disk_count - 8;
    first = std::min(ends[0], last_start);
    const __mmask8 first_lanes = window_lanes(first, first_position);
    if (first_lanes == 0xFF) {
      windows = 1;
      return;
    }
    const unsigned outside = ~static_cast<unsigned>(first_lanes) & 0xFFu;
    second = std::min(ends[__builtin_ctz(outside)], last_start);
    second_lanes = window_lanes(second, second_position);
    windows = (first_lanes | second_lanes) == 0xFF ? 2 : 0;
  }

  __m256i index;
  __m512i first_position{}, second_position{};  // lane -> position in its window
  std::int32_t first = 0, second = 0;           // windows' first disks
  __mmask8 second_lanes = 0;                    // lanes read from the second window
  int windows = 0;

 private:
  // The lanes whose index lies in [start, start + 8), and each lane's position there.
  __mmask8 window_lanes(std::int32_t start, __m512i& position) const {
    const __m256i offset = _mm256_sub_epi32(index, _mm256_set1_epi32(start));
    position = _mm512_cvtepu32_epi64(offset);
    return _mm256_cmplt_epu32_mask(offset, _mm256_set1_epi32(8));
  }
};

// Reads values[index[l]] for the 8 lanes of a block, in the three ways EndWindows allows. The
// block's code is compiled for each pair of ways (with_end_fetches), so that reading a field
// is one load and a permute, or two and two permutes, without a branch.
class OneWindow {
 public:
  explicit OneWindow(const EndWindows& w) : first_(w.first), position_(w.first_position) {}
  __m512d operator()(const double* values) const {
    return _mm512_permutexvar_pd(position_, _mm512_loadu_pd(values + first_));
  }

 private:
  std::int32_t first_;
  __m512i position_;
};

class TwoWindows {
 public:
  explicit TwoWindows(const EndWindows& w)
      : first_(w.first),
        second_(w.second),
        first_position_(w.first_position),
        second_position_(w.second_position),
        second_lanes_(w.second_lanes) {}
  __m512d operator()(const double* values) const {
    return _mm512_mask_permutexvar_pd(
        _mm512_permutexvar_pd(first_position_, _mm512_loadu_pd(values + first_)), second_lanes_,
        second_position_, _mm512_loadu_pd(values + second_));
  }

 private:
  std::int32_t first_, second_;
  __m512i first_position_, second_position_;
  __mmask8 second_lanes_;
};

class GatherFetch {
 public:
  explicit GatherFetch(const EndWindows& w) : index_(w.index) {}
  __m512d operator()(const double* values) const { return _mm512_i32gather_pd(index_, values, 8); }

 private:
  __m256i index_;
};

// Runs block(a, b) with the fetches of both ends of the pairs at i and j: windows where they
// fit (in a packing the first ends mostly fit one, the second ends two), else gathers.
template <class Block>
void with_end_fetches(const std::int32_t* i, const std::int32_t* j, std::int32_t disk_count,
                      Block block) {
  const EndWindows a(i, disk_count), b(j, disk_count);
  if (a.windows == 1 && b.windows == 2) return block(OneWindow(a), TwoWindows(b));
  if (a.windows == 1 && b.windows == 1) return block(OneWindow(a), OneWindow(b));
  if (a.windows == 2 && b.windows == 2) return block(TwoWindows(a), TwoWindows(b));
  if (a.windows == 2 && b.windows == 1) return block(TwoWindows(a), OneWindow(b));
  block(GatherFetch(a), GatherFetch(b));
}

// Constants of 8 bonds or of their end disks: one value in a register, or read per item.
inline __m512d bond_values(double value, std::size_t) {
  return _mm512_set1_pd(value);
}
inline __m512d bond_values(const double* values, std::size_t k) {
  return _mm512_loadu_pd(values + k);
}
template <class Fetch>
__m512d disk_values(double value, const Fetch&) {
  return _mm512_set1_pd(value);
}
template <class Fetch>
__m512d disk_values(const double* values, const Fetch& fetch) {
  return fetch(values);
}

// Writes the forces of bonds k..k+7 as their 8 PairForce records {fx, fy, torque_i, torque_j}.
inline void store_pair_forces(PairForce* out, __m512d fx, __m512d fy, __m512d ti, __m512d tj) {
  const __m512i low_pairs = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
  const __m512i high_pairs = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
  const __m512i first_records = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11);
  const __m512i next_records = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
  const __m512d f_low = _mm512_permutex2var_pd(fx, low_pairs, fy);  // fx0 fy0 .. fx3 fy3
  const __m512d f_high = _mm512_permutex2var_pd(fx, high_pairs, fy);
  const __m512d t_low = _mm512_permutex2var_pd(ti, low_pairs, tj);
  const __m512d t_high = _mm512_permutex2var_pd(ti, high_pairs, tj);
  double* o = reinterpret_cast<double*>(out);
  _mm512_storeu_pd(o, _mm512_permutex2var_pd(f_low, first_records, t_low));
  _mm512_storeu_pd(o + 8, _mm512_permutex2var_pd(f_low, next_records, t_low));
  _mm512_storeu_pd(o + 16, _mm512_permutex2var_pd(f_high, first_records, t_high));
  _mm512_storeu_pd(o + 24, _mm512_permutex2var_pd(f_high, next_records, t_high));
}

// A per-pair constant of the pairs k..k+7 that may be shared by all (mask 0).
inline __m512d uniform_values(const UniformArray& values, std::size_t k) {
  return values.mask == 0 ? _mm512_set1_pd(values.data[0]) : _mm512_loadu_pd(values.data + k);
}

// The mask of lanes whose state byte (8 consecutive bytes at `bytes`) equals `value`.
inline __mmask8 lanes_equal(const std::uint8_t* bytes, std::uint8_t value) {
  const __m128i b = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(bytes));
  return static_cast<__mmask8>(
      _mm_cmpeq_epi8_mask(b, _mm_set1_epi8(static_cast<char>(value))));  // 8 of 16
}

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
