// The bond loop (bond_loop of step_loops.hpp) written with AVX-512 intrinsics, for the
// AVX-512 path (step_kernels_avx512.cpp).
//
// Why: the compiler's vectorized loop reads the two ends of 8 bonds with 10 gathers (x, y, vx,
// vy, omega at each end); out of cache they dominate the step. Here the ends are read from
// windows of consecutive disks (pair_blocks_avx512.hpp), which halved the bond loop's
// time at 10^6 disks.
//
// The arithmetic is the generic loop's, operation for operation (no fused multiply-add, the
// build uses -ffp-contract=off), so every result has the same bits; a test compares the two.
#pragma once
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "bonds/parallel_bond_law.hpp"
#include "core/uniform_array.hpp"
#include "solver/kernels/pair_blocks_avx512.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

// Bonds [begin, end) in blocks of 8 (the rest by `tail`, the generic loop). Same contract and
// same bits as bond_loop.
template <class Kernel, class Constants, class Rest, class Tail>
std::uint64_t bond_loop_avx512(const Kernel& K, const Constants C, const Rest rest,
                               std::size_t begin, std::size_t end, Tail tail) {
  static_assert(sizeof(BondState) == 1 && sizeof(PairForce) == 4 * sizeof(double));
  // Local copies: the stores through double* below could otherwise alias K's fields.
  const double* __restrict x = K.disks.x;
  const double* __restrict y = K.disks.y;
  const double* __restrict vx = K.disks.vx;
  const double* __restrict vy = K.disks.vy;
  const double* __restrict om = K.disks.omega;
  double* __restrict fn_arr = K.fn;
  double* __restrict fs_arr = K.fs;
  double* __restrict mo_arr = K.moment;
  BondState* __restrict state = K.state;
  PairForce* __restrict out = K.force;
  const std::int32_t* __restrict bi = K.i;
  const std::int32_t* __restrict bj = K.j;
  const std::int32_t disk_count = K.disks.count;
  const __m512d dt = _mm512_set1_pd(K.dt), tan_friction = _mm512_set1_pd(K.tan_friction);
  const __m512d half = _mm512_set1_pd(0.5), one = _mm512_set1_pd(1.0);
  std::uint64_t broken = 0;
  std::size_t k = begin;
  auto block = [&](const auto& a, const auto& b) {
    const __mmask8 was_intact = lanes_equal(reinterpret_cast<const std::uint8_t*>(state + k),
                                            static_cast<std::uint8_t>(BondState::intact));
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
        _mm512_add_pd(_mm512_loadu_pd(fs_arr + k), _mm512_mul_pd(bond_values(C.ks, k), slide));
    const __m512d moment = _mm512_add_pd(
        _mm512_loadu_pd(mo_arr + k),
        _mm512_mul_pd(bond_values(C.kb, k), _mm512_mul_pd(_mm512_sub_pd(om_b, om_a), dt)));
    // parallel_bond_failure, as masks: a bond holds unless it fails in tension or shear.
    const __mmask8 tension = _mm512_cmp_pd_mask(
        _mm512_add_pd(fn, _mm512_mul_pd(_mm512_abs_pd(moment), bond_values(C.moment_factor, k))),
        bond_values(C.tension_limit, k), _CMP_GE_OQ);
    const __m512d shear_strength =
        _mm512_sub_pd(bond_values(C.shear_limit, k), _mm512_mul_pd(fn, tan_friction));
    const __mmask8 shear = _mm512_cmp_pd_mask(_mm512_abs_pd(fs), shear_strength, _CMP_GE_OQ);
    const __mmask8 holds = was_intact & ~tension & ~shear;
    _mm512_mask_storeu_pd(fn_arr + k, was_intact, fn);
    _mm512_mask_storeu_pd(fs_arr + k, was_intact, fs);
    _mm512_mask_storeu_pd(mo_arr + k, was_intact, moment);
    if (const __mmask8 failed = was_intact & ~holds) {  // rare: the mode of each, one by one
      broken += static_cast<std::uint64_t>(__builtin_popcount(failed));
      for (int l = 0; l < 8; ++l)
        if ((failed >> l) & 1u)
          state[k + l] = parallel_bond_failure({fn_arr[k + l], fs_arr[k + l], mo_arr[k + l]},
                                               constant_of(C.tension_limit, k + l),
                                               constant_of(C.moment_factor, k + l),
                                               constant_of(C.shear_limit, k + l), K.tan_friction);
    }
    store_pair_forces(out + k,
                      _mm512_maskz_sub_pd(holds, _mm512_mul_pd(fn, nx), _mm512_mul_pd(fs, ny)),
                      _mm512_maskz_add_pd(holds, _mm512_mul_pd(fn, ny), _mm512_mul_pd(fs, nx)),
                      _mm512_maskz_add_pd(holds, _mm512_mul_pd(arm_a, fs), moment),
                      _mm512_maskz_sub_pd(holds, _mm512_mul_pd(arm_b, fs), moment));
  };
  for (; k + 8 <= end; k += 8) with_end_fetches(bi + k, bj + k, disk_count, block);
  return broken + tail(k, end);
}

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
