// The disk-disk contact loop (contact_loop of step_loops.hpp) for the linear contact law,
// written with AVX-512 intrinsics for the AVX-512 path (step_kernels_avx512.cpp). (Samples
// with smooth joints run the portable loop, which branches per contact kind.)
//
// Why: the portable loop branches on each pair (apart or touching, sliding or not), so the
// compiler leaves it scalar; at 10^6 unbonded contacts it took most of a step. Here all 8
// pairs of a block are computed and the results selected by masks, and the ends are read
// from windows of consecutive disks (pair_blocks_avx512.hpp).
//
// Every value is formed by the same operations as in the portable loop and
// linear_contact (contact/linear_contact_law.hpp), so every result has the same bits; a test
// compares the two.
#pragma once
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "contact/contact_list.hpp"
#include "solver/kernels/pair_blocks_avx512.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

// Contacts [begin, end) in blocks of 8 (the rest by `tail`, the portable loop).
template <class Kernel, class Tail>
void contact_loop_avx512(const Kernel& K, std::size_t begin, std::size_t end, Tail tail) {
  const double* __restrict x = K.disks.x;
  const double* __restrict y = K.disks.y;
  const double* __restrict vx = K.disks.vx;
  const double* __restrict vy = K.disks.vy;
  const double* __restrict om = K.disks.omega;
  // Local copies: the stores through double* below could otherwise alias K's and the list's
  // fields. The per-pair constants stay UniformArrays (a mask test per block, predicted).
  ContactList& C = *K.contacts;
  const double* __restrict radius = K.radius;
  const std::int32_t* __restrict ci = C.i.data();
  const std::int32_t* __restrict cj = C.j.data();
  double* __restrict fn_arr = C.fn.data();
  double* __restrict fs_arr = C.fs.data();
  double* __restrict slip_arr = C.slip_work.data();
  PairForce* __restrict out = K.force;
  const UniformArray touch = K.touch, kn = K.kn, ks_of = K.ks, friction = K.friction;
  const std::int32_t disk_count = K.disks.count;
  const __m512d dt = _mm512_set1_pd(K.dt), half = _mm512_set1_pd(0.5), zero = _mm512_setzero_pd();
  const __m512d sign_bit = _mm512_set1_pd(-0.0);
  std::size_t k = begin;
  auto block = [&](const auto& a, const auto& b) {
    const __m512d dx = _mm512_sub_pd(b(x), a(x)), dy = _mm512_sub_pd(b(y), a(y));
    const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    const __m512d rsum = uniform_values(touch, k);
    // Apart pairs lose their shear history and exert nothing.
    const __mmask8 touching =
        static_cast<__mmask8>(~_mm512_cmp_pd_mask(d2, _mm512_mul_pd(rsum, rsum), _CMP_GE_OQ));
    const __m512d d = _mm512_sqrt_pd(d2);
    const __m512d nx = _mm512_div_pd(dx, d), ny = _mm512_div_pd(dy, d);
    const __m512d overlap = _mm512_sub_pd(rsum, d);
    const __m512d half_overlap = _mm512_mul_pd(half, overlap);
    const __m512d arm_a = _mm512_sub_pd(a(radius), half_overlap);
    const __m512d arm_b = _mm512_sub_pd(b(radius), half_overlap);
    const __m512d along = _mm512_mul_pd(_mm512_sub_pd(b(vy), a(vy)), nx);
    const __m512d across = _mm512_mul_pd(_mm512_sub_pd(b(vx), a(vx)), ny);
    const __m512d slide = _mm512_mul_pd(
        _mm512_sub_pd(_mm512_sub_pd(_mm512_sub_pd(along, across), _mm512_mul_pd(b(om), arm_b)),
                      _mm512_mul_pd(a(om), arm_a)),
        dt);
    // linear_contact: nothing when the overlap is not positive (a NaN goes on, as there);
    // Coulomb limit on the shear.
    const __mmask8 pressed = touching & _mm512_cmp_pd_mask(overlap, zero, _CMP_NLE_UQ);
    const __m512d ks = uniform_values(ks_of, k);
    const __m512d fn = _mm512_maskz_mul_pd(pressed, uniform_values(kn, k), overlap);
    const __m512d trial =
        _mm512_maskz_add_pd(pressed, _mm512_loadu_pd(fs_arr + k), _mm512_mul_pd(ks, slide));
    const __m512d limit = _mm512_mul_pd(uniform_values(friction, k), fn);
    const __mmask8 sliding = pressed & _mm512_cmp_pd_mask(_mm512_abs_pd(trial), limit, _CMP_GT_OQ);
    // copysign(limit, trial)
    const __m512d limited =
        _mm512_or_pd(_mm512_andnot_pd(sign_bit, limit), _mm512_and_pd(sign_bit, trial));
    const __m512d slip = _mm512_maskz_div_pd(
        sliding, _mm512_mul_pd(_mm512_abs_pd(_mm512_sub_pd(trial, limited)), limit), ks);
    const __m512d fs = _mm512_mask_blend_pd(sliding, trial, limited);
    _mm512_storeu_pd(fn_arr + k, fn);
    _mm512_storeu_pd(fs_arr + k, fs);
    // Most pairs stick: only lanes with slip work touch that array.
    const __mmask8 slipped = _mm512_cmp_pd_mask(slip, zero, _CMP_NEQ_UQ);
    if (slipped) {
      double* s = slip_arr + k;
      _mm512_mask_storeu_pd(s, slipped, _mm512_add_pd(_mm512_maskz_loadu_pd(slipped, s), slip));
    }
    // Compression pushes i away from j (along -n).
    const __m512d minus_fn = _mm512_xor_pd(fn, sign_bit);
    store_pair_forces(
        out + k, _mm512_maskz_sub_pd(touching, _mm512_mul_pd(minus_fn, nx), _mm512_mul_pd(fs, ny)),
        _mm512_maskz_add_pd(touching, _mm512_mul_pd(minus_fn, ny), _mm512_mul_pd(fs, nx)),
        _mm512_maskz_mul_pd(touching, arm_a, fs), _mm512_maskz_mul_pd(touching, arm_b, fs));
  };
  for (; k + 8 <= end; k += 8) with_end_fetches(ci + k, cj + k, disk_count, block);
  tail(k, end);
}

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
