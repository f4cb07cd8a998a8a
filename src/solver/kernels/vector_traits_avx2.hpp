// The AVX2 lanes of the block kernels (pair_blocks.hpp, bond_loop_blocks.hpp,
// contact_loop_blocks.hpp): 4 doubles a register. Lane masks are vectors of all-ones or zero
// lanes, so selections are blends and ANDs; arithmetic is the vectors' own operators (GCC's
// _mm256_add_pd is the same +). Only step_kernels_avx2.cpp, compiled for x86-64-v3, includes
// it; internal linkage as in step_loops.hpp.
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

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

struct Avx2Lanes {
  static constexpr int lanes = 4;
  static constexpr unsigned all_lanes = 0xF;
  using V = __m256d;
  using Mask = __m256d;      // all-ones lanes
  using Index = __m128i;     // 4 disk indices
  using Position = __m256i;  // lane -> position in a window, as the 32-bit halves of a double

  static V set1(double v) { return _mm256_set1_pd(v); }
  static V zero() { return _mm256_setzero_pd(); }
  static V load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, V v) { _mm256_storeu_pd(p, v); }
  static V sqrt(V v) { return _mm256_sqrt_pd(v); }
  static V abs(V v) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), v); }
  static V negate(V v) { return _mm256_xor_pd(v, _mm256_set1_pd(-0.0)); }
  // The magnitude of `magnitude` with the sign of `sign` (std::copysign).
  static V copysign(V magnitude, V sign) {
    const V sign_bit = _mm256_set1_pd(-0.0);
    return _mm256_or_pd(_mm256_andnot_pd(sign_bit, magnitude), _mm256_and_pd(sign_bit, sign));
  }

  template <int Predicate>
  static Mask compare(V a, V b) {
    return _mm256_cmp_pd(a, b, Predicate);
  }
  static Mask mask_and(Mask a, Mask b) { return _mm256_and_pd(a, b); }
  static Mask mask_or(Mask a, Mask b) { return _mm256_or_pd(a, b); }
  static Mask and_not(Mask a, Mask b) { return _mm256_andnot_pd(a, b); }  // ~a & b
  static unsigned bits(Mask m) { return static_cast<unsigned>(_mm256_movemask_pd(m)); }
  // v where m, else +0.0.
  static V zero_unless(Mask m, V v) { return _mm256_and_pd(m, v); }
  static V blend(Mask m, V if_not, V if_so) { return _mm256_blendv_pd(if_not, if_so, m); }
  // Writes value where m and old elsewhere: a full store, which fetches the line anyway.
  static void store_where(double* p, Mask m, V value, V old) { store(p, blend(m, old, value)); }
  // p[l] += v[l] where m.
  static void add_where(double* p, Mask m, V v) {
    const V old = load(p);
    store(p, blend(m, old, old + v));
  }

  // The lanes whose byte (4 consecutive bytes at `bytes`) equals `value`.
  static Mask bytes_equal(const std::uint8_t* bytes, std::uint8_t value) {
    std::int32_t four;
    std::memcpy(&four, bytes, sizeof four);
    const __m256i b = _mm256_cvtepu8_epi64(_mm_cvtsi32_si128(four));
    return _mm256_castsi256_pd(_mm256_cmpeq_epi64(b, _mm256_set1_epi64x(value)));
  }

  // The lanes whose byte (4 consecutive bytes at `bytes`) has `bit` clear.
  static Mask bits_clear(const std::uint8_t* bytes, std::uint8_t bit) {
    std::int32_t four;
    std::memcpy(&four, bytes, sizeof four);
    const __m256i b = _mm256_cvtepu8_epi64(_mm_cvtsi32_si128(four));
    const __m256i set = _mm256_and_si256(b, _mm256_set1_epi64x(bit));
    return _mm256_castsi256_pd(_mm256_cmpeq_epi64(set, _mm256_setzero_si256()));
  }
  // Lane-wise maximum: b where either is NaN (vmaxpd).
  static V max(V a, V b) { return _mm256_max_pd(a, b); }
  // The largest lane (lanes hold no NaN).
  static double max_lane(V v) {
    double lane[4];
    _mm256_storeu_pd(lane, v);
    return *std::max_element(lane, lane + 4);
  }

  // Writes 4 PairForce records {fx, fy, torque_i, torque_j} (a 4 x 4 transpose); Streamed:
  // with non-temporal stores, to a 32-byte aligned `out` (pair_blocks.hpp, streams_records).
  template <bool Streamed>
  static void store_pair_forces(PairForce* out, V fx, V fy, V ti, V tj) {
    const V f_even = _mm256_unpacklo_pd(fx, fy);  // fx0 fy0 fx2 fy2
    const V f_odd = _mm256_unpackhi_pd(fx, fy);   // fx1 fy1 fx3 fy3
    const V t_even = _mm256_unpacklo_pd(ti, tj);
    const V t_odd = _mm256_unpackhi_pd(ti, tj);
    double* o = reinterpret_cast<double*>(out);
    put<Streamed>(o, _mm256_permute2f128_pd(f_even, t_even, 0x20));
    put<Streamed>(o + 4, _mm256_permute2f128_pd(f_odd, t_odd, 0x20));
    put<Streamed>(o + 8, _mm256_permute2f128_pd(f_even, t_even, 0x31));
    put<Streamed>(o + 12, _mm256_permute2f128_pd(f_odd, t_odd, 0x31));
  }
  static constexpr std::size_t stream_alignment = 32;
  template <bool Streamed>
  static void put(double* p, V v) {
    if constexpr (Streamed)
      _mm256_stream_pd(p, v);
    else
      store(p, v);
  }

  // Reading values[index[l]] (pair_blocks.hpp, EndWindows).
  static Index load_index(const std::int32_t* p) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  }
  // The lanes whose index lies in [start, start + 4), as bits and as a mask, and each lane's
  // position there.
  static unsigned window(Index index, std::int32_t start, Position& position, Mask& mask) {
    const __m128i offset = _mm_sub_epi32(index, _mm_set1_epi32(start));
    // 0 <= offset < 4 as unsigned numbers: offset is its own minimum with 3.
    const __m128i inside = _mm_cmpeq_epi32(offset, _mm_min_epu32(offset, _mm_set1_epi32(3)));
    // Lane l reads the two halves 2 o_l and 2 o_l + 1 of the double at offset o_l.
    const __m256i twice =
        _mm256_permutevar8x32_epi32(_mm256_castsi128_si256(_mm_add_epi32(offset, offset)),
                                    _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3));
    position = _mm256_add_epi32(twice, _mm256_setr_epi32(0, 1, 0, 1, 0, 1, 0, 1));
    mask = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(inside));
    return static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(inside)));
  }
  // The double at position[l] of v in lane l.
  static V permute(V v, Position position) {
    return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), position));
  }
  // permute(a, pa), with the lanes of `from_b` taken from permute(b, pb).
  static V permute2(V a, Position pa, V b, Position pb, Mask from_b) {
    return _mm256_blendv_pd(permute(a, pa), permute(b, pb), from_b);
  }
  static V gather(const double* values, Index index) {
    return _mm256_i32gather_pd(values, index, 8);
  }
  // Reading a block's windows from its table entry (pair_block_windows.hpp): 8 index bytes,
  // two per lane (the halves of its double); a half's bit 3 says the second window.
  static Position table_index(const std::uint8_t* bytes) {
    return _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(bytes)));
  }
  static V from_windows(V first, V second, Position index) {
    // permute reads the index's low 3 bits; bit 3 of the lower half, shifted to the lane's
    // sign bit, picks the second window.
    const Mask from_second = _mm256_castsi256_pd(_mm256_slli_epi64(index, 60));
    return _mm256_blendv_pd(permute(first, index), permute(second, index), from_second);
  }
};

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
