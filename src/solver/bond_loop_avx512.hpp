// The bond loop of bond_kernel (solver/step_kernels.hpp) written with AVX-512 intrinsics, for
// builds whose target has AVX-512 F, VL and BW (the native build on such a processor).
//
// Why: the compiler's vectorized loop reads the two ends of 8 bonds with 10 gathers (x, y, vx,
// vy, omega at each end), and on current x86 cores a gather costs several times a load; out
// of cache they dominate the step. Bonds are stored in the order of their first disk, and
// in a packing the 8 bonds of a block join a few nearby disks to a few others, so each end's
// indices fall in one or two windows of 8 consecutive disks: two plain loads and permutes
// give the same values as a gather. A block whose indices do not fit falls back to gathers.
//
// The arithmetic is the generic loop's, operation for operation (no fused multiply-add, the
// build uses -ffp-contract=off), so every result has the same bits; a test compares the two.
#pragma once
#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__)
#define DEMDFN_BOND_LOOP_AVX512 1
#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "bonds/parallel_bond_law.hpp"
#include "core/uniform_array.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn::detail {

// Reads values[index[l]] for the 8 lanes of a block of bonds: from one or two windows of 8
// consecutive disks with permutes when every index falls in them, else with a gather.
class LaneFetch {
 public:
  // disk_count >= 8: both windows lie inside the disk arrays.
  LaneFetch(__m256i index, std::int32_t disk_count) : index_(index) {
    const __m512i wide = _mm512_castsi256_si512(index);
    const std::int32_t lowest = _mm512_mask_reduce_min_epi32(0xFF, wide);
    first_ = std::min(lowest, disk_count - 8);
    const __m256i in_first = _mm256_sub_epi32(index, _mm256_set1_epi32(first_));
    const __mmask8 first_lanes = _mm256_cmplt_epu32_mask(in_first, _mm256_set1_epi32(8));
    first_lane_of_ = _mm512_cvtepu32_epi64(in_first);
    if (first_lanes == 0xFF) {
      windows_ = 1;
      return;
    }
    const std::int32_t highest = _mm512_mask_reduce_max_epi32(0xFF, wide);
    second_ = std::max(highest - 7, 0);
    const __m256i in_second = _mm256_sub_epi32(index, _mm256_set1_epi32(second_));
    second_lanes_ = _mm256_cmplt_epu32_mask(in_second, _mm256_set1_epi32(8));
    second_lane_of_ = _mm512_cvtepu32_epi64(in_second);
    windows_ = (first_lanes | second_lanes_) == 0xFF ? 2 : 0;
  }

  __m512d operator()(const double* values) const {
    if (windows_ == 1)
      return _mm512_permutexvar_pd(first_lane_of_, _mm512_loadu_pd(values + first_));
    if (windows_ == 2)
      return _mm512_mask_permutexvar_pd(
          _mm512_permutexvar_pd(first_lane_of_, _mm512_loadu_pd(values + first_)), second_lanes_,
          second_lane_of_, _mm512_loadu_pd(values + second_));
    return _mm512_i32gather_pd(index_, values, 8);
  }

 private:
  __m256i index_;
  __m512i first_lane_of_, second_lane_of_;  // lane -> position in its window
  std::int32_t first_ = 0, second_ = 0;     // windows' first disks
  __mmask8 second_lanes_ = 0;               // lanes read from the second window
  int windows_ = 0;                         // 1 or 2; 0: gather
};

// Constants of 8 bonds or of their end disks: one value in a register, or read per item.
inline __m512d bond_values(double value, std::size_t) {
  return _mm512_set1_pd(value);
}
inline __m512d bond_values(const double* values, std::size_t k) {
  return _mm512_loadu_pd(values + k);
}
inline __m512d disk_values(double value, const LaneFetch&) {
  return _mm512_set1_pd(value);
}
inline __m512d disk_values(const double* values, const LaneFetch& fetch) {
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

// Bonds [begin, end) in blocks of 8 (the rest by `tail`, the generic loop). Same contract and
// same bits as detail::bond_loop.
template <class Kernel, class Constants, class Rest, class Tail>
std::uint64_t bond_loop_avx512(const Kernel& K, const Constants C, const Rest rest,
                               std::size_t begin, std::size_t end, Tail tail) {
  static_assert(sizeof(BondState) == 1 && sizeof(PairForce) == 4 * sizeof(double));
  const double* x = K.disks.x;
  const double* y = K.disks.y;
  const double* vx = K.disks.vx;
  const double* vy = K.disks.vy;
  const double* om = K.disks.omega;
  const __m512d dt = _mm512_set1_pd(K.dt), tan_friction = _mm512_set1_pd(K.tan_friction);
  const __m512d half = _mm512_set1_pd(0.5), one = _mm512_set1_pd(1.0);
  std::uint64_t broken = 0;
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    const __m128i state = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(K.state + k));
    const auto was_intact =
        static_cast<__mmask8>(_mm_cmpeq_epi8_mask(state, _mm_setzero_si128()));  // 8 of 16
    const LaneFetch a(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(K.i + k)), K.disk_count);
    const LaneFetch b(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(K.j + k)), K.disk_count);
    const __m512d dx = _mm512_sub_pd(b(x), a(x)), dy = _mm512_sub_pd(b(y), a(y));
    const __m512d d = _mm512_sqrt_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)));
    const __m512d inv_d = _mm512_div_pd(one, d);
    const __m512d nx = _mm512_mul_pd(dx, inv_d), ny = _mm512_mul_pd(dy, inv_d);
    const __m512d ra = disk_values(C.radius, a), rb = disk_values(C.radius, b);
    const __m512d half_gap = _mm512_mul_pd(half, _mm512_sub_pd(_mm512_sub_pd(d, ra), rb));
    const __m512d arm_a = _mm512_add_pd(ra, half_gap), arm_b = _mm512_add_pd(rb, half_gap);
    const __m512d om_a = a(om), om_b = b(om);
    const __m512d along = _mm512_mul_pd(_mm512_sub_pd(b(vy), a(vy)), nx);
    const __m512d across = _mm512_mul_pd(_mm512_sub_pd(b(vx), a(vx)), ny);
    const __m512d slide = _mm512_mul_pd(
        _mm512_sub_pd(_mm512_sub_pd(_mm512_sub_pd(along, across), _mm512_mul_pd(om_b, arm_b)),
                      _mm512_mul_pd(om_a, arm_a)),
        dt);
    // parallel_bond_update
    const __m512d fn = _mm512_mul_pd(bond_values(C.kn, k), _mm512_sub_pd(d, bond_values(rest, k)));
    const __m512d fs =
        _mm512_add_pd(_mm512_loadu_pd(K.fs + k), _mm512_mul_pd(bond_values(C.ks, k), slide));
    const __m512d moment = _mm512_add_pd(
        _mm512_loadu_pd(K.moment + k),
        _mm512_mul_pd(bond_values(C.kb, k), _mm512_mul_pd(_mm512_sub_pd(om_b, om_a), dt)));
    // parallel_bond_failure, as masks: a bond holds unless it fails in tension or shear.
    const __mmask8 tension = _mm512_cmp_pd_mask(
        _mm512_add_pd(fn, _mm512_mul_pd(_mm512_abs_pd(moment), bond_values(C.moment_factor, k))),
        bond_values(C.tension_limit, k), _CMP_GE_OQ);
    const __m512d shear_strength =
        _mm512_sub_pd(bond_values(C.shear_limit, k), _mm512_mul_pd(fn, tan_friction));
    const __mmask8 shear = _mm512_cmp_pd_mask(_mm512_abs_pd(fs), shear_strength, _CMP_GE_OQ);
    const __mmask8 holds = was_intact & ~tension & ~shear;
    _mm512_mask_storeu_pd(K.fn + k, was_intact, fn);
    _mm512_mask_storeu_pd(K.fs + k, was_intact, fs);
    _mm512_mask_storeu_pd(K.moment + k, was_intact, moment);
    if (const __mmask8 failed = was_intact & ~holds) {  // rare: the mode of each, one by one
      broken += static_cast<std::uint64_t>(__builtin_popcount(failed));
      for (int l = 0; l < 8; ++l)
        if ((failed >> l) & 1u)
          K.state[k + l] = parallel_bond_failure({K.fn[k + l], K.fs[k + l], K.moment[k + l]},
                                                 constant_of(C.tension_limit, k + l),
                                                 constant_of(C.moment_factor, k + l),
                                                 constant_of(C.shear_limit, k + l), K.tan_friction);
    }
    store_pair_forces(K.force + k,
                      _mm512_maskz_sub_pd(holds, _mm512_mul_pd(fn, nx), _mm512_mul_pd(fs, ny)),
                      _mm512_maskz_add_pd(holds, _mm512_mul_pd(fn, ny), _mm512_mul_pd(fs, nx)),
                      _mm512_maskz_add_pd(holds, _mm512_mul_pd(arm_a, fs), moment),
                      _mm512_maskz_sub_pd(holds, _mm512_mul_pd(arm_b, fs), moment));
  }
  return broken + tail(k, end);
}

}  // namespace demdfn::detail

#pragma GCC diagnostic pop
#endif
