// The bond loop (bond_loop of step_loops.hpp) written with AVX2 intrinsics, for the AVX2 path
// (step_kernels_avx2.cpp): 4 bonds a block, their ends read from windows of consecutive disks
// (pair_blocks_avx2.hpp), as the AVX-512 loop (bond_loop_avx512.hpp) does with 8.
//
// Why: without AVX-512 the compiler's loop reads the ends with AVX2 gathers, which are slow on
// AMD cores, and the bond loop took 40 % of a real run on such a machine.
//
// The arithmetic is the portable loop's, operation for operation (no fused multiply-add: the
// build uses -ffp-contract=off), so every result has the same bits; a test compares them. The
// fields a bond that is not intact keeps are written back with their own values (a blend and
// a full store), which changes no bit and costs no traffic: the store fetches the line anyway.
#pragma once
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "bonds/parallel_bond_law.hpp"
#include "core/uniform_array.hpp"
#include "solver/kernels/pair_blocks_avx2.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

// Bonds [begin, end) in blocks of 4 (the rest by `tail`, the portable loop). Same contract and
// same bits as bond_loop.
template <class Kernel, class Constants, class Rest, class Tail>
std::uint64_t bond_loop_avx2(const Kernel& K, const Constants C, const Rest rest, std::size_t begin,
                             std::size_t end, Tail tail) {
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
  const __m256d dt = _mm256_set1_pd(K.dt), tan_friction = _mm256_set1_pd(K.tan_friction);
  const __m256d half = _mm256_set1_pd(0.5), one = _mm256_set1_pd(1.0);
  std::uint64_t broken = 0;
  std::size_t k = begin;
  auto block = [&](const auto& a, const auto& b) {
    const __m256d was_intact = lanes_equal4(reinterpret_cast<const std::uint8_t*>(state + k),
                                            static_cast<std::uint8_t>(BondState::intact));
    const __m256d dx = _mm256_sub_pd(b(x), a(x)), dy = _mm256_sub_pd(b(y), a(y));
    const __m256d d = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)));
    const __m256d inv_d = _mm256_div_pd(one, d);
    const __m256d nx = _mm256_mul_pd(dx, inv_d), ny = _mm256_mul_pd(dy, inv_d);
    const __m256d ra = disk_values4(C.radius, a), rb = disk_values4(C.radius, b);
    const __m256d half_gap = _mm256_mul_pd(half, _mm256_sub_pd(_mm256_sub_pd(d, ra), rb));
    const __m256d arm_a = _mm256_add_pd(ra, half_gap), arm_b = _mm256_add_pd(rb, half_gap);
    const __m256d om_a = a(om), om_b = b(om);
    const __m256d along = _mm256_mul_pd(_mm256_sub_pd(b(vy), a(vy)), nx);
    const __m256d across = _mm256_mul_pd(_mm256_sub_pd(b(vx), a(vx)), ny);
    const __m256d slide = _mm256_mul_pd(
        _mm256_sub_pd(_mm256_sub_pd(_mm256_sub_pd(along, across), _mm256_mul_pd(om_b, arm_b)),
                      _mm256_mul_pd(om_a, arm_a)),
        dt);
    // parallel_bond_update
    const __m256d fn_old = _mm256_loadu_pd(fn_arr + k);
    const __m256d fs_old = _mm256_loadu_pd(fs_arr + k);
    const __m256d moment_old = _mm256_loadu_pd(mo_arr + k);
    const __m256d fn =
        _mm256_mul_pd(bond_values4(C.kn, k), _mm256_sub_pd(d, bond_values4(rest, k)));
    const __m256d fs = _mm256_add_pd(fs_old, _mm256_mul_pd(bond_values4(C.ks, k), slide));
    const __m256d moment = _mm256_add_pd(
        moment_old,
        _mm256_mul_pd(bond_values4(C.kb, k), _mm256_mul_pd(_mm256_sub_pd(om_b, om_a), dt)));
    // parallel_bond_failure, as lane masks: a bond holds unless it fails in tension or shear.
    const __m256d tension = _mm256_cmp_pd(
        _mm256_add_pd(fn, _mm256_mul_pd(abs4(moment), bond_values4(C.moment_factor, k))),
        bond_values4(C.tension_limit, k), _CMP_GE_OQ);
    const __m256d shear_strength =
        _mm256_sub_pd(bond_values4(C.shear_limit, k), _mm256_mul_pd(fn, tan_friction));
    const __m256d shear = _mm256_cmp_pd(abs4(fs), shear_strength, _CMP_GE_OQ);
    const __m256d holds = _mm256_andnot_pd(_mm256_or_pd(tension, shear), was_intact);
    _mm256_storeu_pd(fn_arr + k, _mm256_blendv_pd(fn_old, fn, was_intact));
    _mm256_storeu_pd(fs_arr + k, _mm256_blendv_pd(fs_old, fs, was_intact));
    _mm256_storeu_pd(mo_arr + k, _mm256_blendv_pd(moment_old, moment, was_intact));
    if (const int failed = _mm256_movemask_pd(_mm256_andnot_pd(holds, was_intact))) {
      // Rare: the mode of each, one by one.
      broken += static_cast<std::uint64_t>(__builtin_popcount(static_cast<unsigned>(failed)));
      for (int l = 0; l < 4; ++l)
        if ((failed >> l) & 1)
          state[k + l] = parallel_bond_failure({fn_arr[k + l], fs_arr[k + l], mo_arr[k + l]},
                                               constant_of(C.tension_limit, k + l),
                                               constant_of(C.moment_factor, k + l),
                                               constant_of(C.shear_limit, k + l), K.tan_friction);
    }
    store_pair_forces4(
        out + k, _mm256_and_pd(holds, _mm256_sub_pd(_mm256_mul_pd(fn, nx), _mm256_mul_pd(fs, ny))),
        _mm256_and_pd(holds, _mm256_add_pd(_mm256_mul_pd(fn, ny), _mm256_mul_pd(fs, nx))),
        _mm256_and_pd(holds, _mm256_add_pd(_mm256_mul_pd(arm_a, fs), moment)),
        _mm256_and_pd(holds, _mm256_sub_pd(_mm256_mul_pd(arm_b, fs), moment)));
  };
  for (; k + 4 <= end; k += 4) with_end_fetches(bi + k, bj + k, disk_count, block);
  return broken + tail(k, end);
}

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
