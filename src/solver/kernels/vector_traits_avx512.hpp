// The AVX-512 lanes of the block kernels (pair_blocks.hpp, bond_loop_blocks.hpp,
// contact_loop_blocks.hpp): 8 doubles a register, lane masks in mask registers, so selections
// are zero-masked operations and masked stores; arithmetic is the vectors' own operators
// (GCC's _mm512_add_pd is the same +). Only step_kernels_avx512.cpp, compiled for x86-64-v4,
// includes it; internal linkage as in step_loops.hpp.
#pragma once
#if !defined(__AVX512F__) || !defined(__AVX512VL__) || !defined(__AVX512BW__)
#error "compile the AVX-512 kernels with -march=x86-64-v4"
#endif
#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

struct Avx512Lanes {
  static constexpr int lanes = 8;
  static constexpr unsigned all_lanes = 0xFF;
  using V = __m512d;
  using Mask = __mmask8;
  using Index = __m256i;     // 8 disk indices
  using Position = __m512i;  // lane -> position in a window

  static V set1(double v) { return _mm512_set1_pd(v); }
  static V zero() { return _mm512_setzero_pd(); }
  static V load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, V v) { _mm512_storeu_pd(p, v); }
  static V sqrt(V v) { return _mm512_sqrt_pd(v); }
  static V abs(V v) { return _mm512_abs_pd(v); }
  static V negate(V v) { return _mm512_xor_pd(v, _mm512_set1_pd(-0.0)); }
  // The magnitude of `magnitude` with the sign of `sign` (std::copysign).
  static V copysign(V magnitude, V sign) {
    const V sign_bit = _mm512_set1_pd(-0.0);
    return _mm512_or_pd(_mm512_andnot_pd(sign_bit, magnitude), _mm512_and_pd(sign_bit, sign));
  }

  template <int Predicate>
  static Mask compare(V a, V b) {
    return _mm512_cmp_pd_mask(a, b, Predicate);
  }
  static Mask mask_and(Mask a, Mask b) { return a & b; }
  static Mask mask_or(Mask a, Mask b) { return a | b; }
  static Mask and_not(Mask a, Mask b) { return static_cast<Mask>(~a & b); }
  static unsigned bits(Mask m) { return m; }
  // v where m, else +0.0 (folded into the operation that makes v: vsubpd {z}).
  static V zero_unless(Mask m, V v) { return _mm512_maskz_mov_pd(m, v); }
  static V blend(Mask m, V if_not, V if_so) { return _mm512_mask_blend_pd(m, if_not, if_so); }
  // Writes value where m (a masked store; `old` is what the other lanes hold).
  static void store_where(double* p, Mask m, V value, V /*old*/) {
    _mm512_mask_storeu_pd(p, m, value);
  }
  // p[l] += v[l] where m.
  static void add_where(double* p, Mask m, V v) {
    _mm512_mask_storeu_pd(p, m, _mm512_maskz_loadu_pd(m, p) + v);
  }

  // The lanes whose byte (8 consecutive bytes at `bytes`) equals `value`.
  static Mask bytes_equal(const std::uint8_t* bytes, std::uint8_t value) {
    const __m128i b = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(bytes));
    return static_cast<Mask>(_mm_cmpeq_epi8_mask(b, _mm_set1_epi8(static_cast<char>(value))));
  }
  // The lanes whose byte (8 consecutive bytes at `bytes`) has `bit` clear.
  static Mask bits_clear(const std::uint8_t* bytes, std::uint8_t bit) {
    const __m128i b = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(bytes));
    return static_cast<Mask>(_mm_testn_epi8_mask(b, _mm_set1_epi8(static_cast<char>(bit))));
  }
  // Lane-wise maximum: b where either is NaN (vmaxpd).
  static V max(V a, V b) { return _mm512_max_pd(a, b); }
  // The largest lane (lanes hold no NaN).
  static double max_lane(V v) {
    double lane[8];
    _mm512_storeu_pd(lane, v);
    return *std::max_element(lane, lane + 8);
  }

  // Writes 8 PairForce records {fx, fy, torque_i, torque_j}; Streamed: with non-temporal
  // stores, to a 64-byte aligned `out` (pair_blocks.hpp, streams_records).
  template <bool Streamed>
  static void store_pair_forces(PairForce* out, V fx, V fy, V ti, V tj) {
    const __m512i low_pairs = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
    const __m512i high_pairs = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
    const __m512i first_records = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11);
    const __m512i next_records = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
    const V f_low = _mm512_permutex2var_pd(fx, low_pairs, fy);  // fx0 fy0 .. fx3 fy3
    const V f_high = _mm512_permutex2var_pd(fx, high_pairs, fy);
    const V t_low = _mm512_permutex2var_pd(ti, low_pairs, tj);
    const V t_high = _mm512_permutex2var_pd(ti, high_pairs, tj);
    double* o = reinterpret_cast<double*>(out);
    put<Streamed>(o, _mm512_permutex2var_pd(f_low, first_records, t_low));
    put<Streamed>(o + 8, _mm512_permutex2var_pd(f_low, next_records, t_low));
    put<Streamed>(o + 16, _mm512_permutex2var_pd(f_high, first_records, t_high));
    put<Streamed>(o + 24, _mm512_permutex2var_pd(f_high, next_records, t_high));
  }
  static constexpr std::size_t stream_alignment = 64;
  template <bool Streamed>
  static void put(double* p, V v) {
    if constexpr (Streamed)
      _mm512_stream_pd(p, v);
    else
      store(p, v);
  }

  // Reading values[index[l]] (pair_blocks.hpp, EndWindows).
  static Index load_index(const std::int32_t* p) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  }
  // The lanes whose index lies in [start, start + 8), as bits and as a mask, and each lane's
  // position there.
  static unsigned window(Index index, std::int32_t start, Position& position, Mask& mask) {
    const __m256i offset = _mm256_sub_epi32(index, _mm256_set1_epi32(start));
    position = _mm512_cvtepu32_epi64(offset);
    mask = _mm256_cmplt_epu32_mask(offset, _mm256_set1_epi32(8));
    return mask;
  }
  // The double at position[l] of v in lane l.
  static V permute(V v, Position position) { return _mm512_permutexvar_pd(position, v); }
  // permute(a, pa), with the lanes of `from_b` taken from permute(b, pb).
  static V permute2(V a, Position pa, V b, Position pb, Mask from_b) {
    return _mm512_mask_permutexvar_pd(permute(a, pa), from_b, pb, b);
  }
  static V gather(const double* values, Index index) {
    return _mm512_i32gather_pd(index, values, 8);
  }
  // Reading a block's windows from its table entry (pair_block_windows.hpp): one index byte
  // per lane, its bit 3 the second window.
  static Position table_index(const std::uint8_t* bytes) {
    return _mm512_cvtepu8_epi64(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(bytes)));
  }
  static V from_windows(V first, V second, Position index) {
    return _mm512_permutex2var_pd(first, index, second);
  }
};

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
