// The disk-disk contact loop of contact_kernel (solver/step_kernels.hpp) for the linear
// contact law, written with AVX-512 intrinsics for builds whose target has AVX-512 F, VL and
// BW. (Samples with smooth joints run the portable loop, which branches per contact kind.)
//
// Why: the portable loop branches on each pair (apart or touching, sliding or not), so the
// compiler leaves it scalar; at 10^6 unbonded contacts it took most of a step. Here all 8
// pairs of a block are computed and the results selected by masks, and the ends are read
// from windows of consecutive disks (solver/pair_blocks_avx512.hpp).
//
// Every value is formed by the same operations as in the portable loop and
// linear_contact (contact/linear_contact_law.hpp), so every result has the same bits; a test
// compares the two.
#pragma once
#include "solver/pair_blocks_avx512.hpp"
#ifdef DEMDFN_PAIR_BLOCKS_AVX512
#define DEMDFN_CONTACT_LOOP_AVX512 1
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "contact/contact_list.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn::detail {

// Contacts [begin, end) in blocks of 8 (the rest by `tail`, the portable loop).
template <class Kernel, class Tail>
void contact_loop_avx512(const Kernel& K, std::size_t begin, std::size_t end, Tail tail) {
  const double* x = K.disks.x;
  const double* y = K.disks.y;
  const double* vx = K.disks.vx;
  const double* vy = K.disks.vy;
  const double* om = K.disks.omega;
  ContactList& C = *K.contacts;
  const __m512d dt = _mm512_set1_pd(K.dt), half = _mm512_set1_pd(0.5), zero = _mm512_setzero_pd();
  const __m512d sign_bit = _mm512_set1_pd(-0.0);
  std::size_t k = begin;
  for (; k + 8 <= end; k += 8) {
    const LaneFetch a(C.i.data() + k, K.disks.count);
    const LaneFetch b(C.j.data() + k, K.disks.count);
    const __m512d dx = _mm512_sub_pd(b(x), a(x)), dy = _mm512_sub_pd(b(y), a(y));
    const __m512d d2 = _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy));
    const __m512d rsum = uniform_values(K.touch, k);
    // Apart pairs lose their shear history and exert nothing.
    const __mmask8 touching =
        static_cast<__mmask8>(~_mm512_cmp_pd_mask(d2, _mm512_mul_pd(rsum, rsum), _CMP_GE_OQ));
    const __m512d d = _mm512_sqrt_pd(d2);
    const __m512d nx = _mm512_div_pd(dx, d), ny = _mm512_div_pd(dy, d);
    const __m512d overlap = _mm512_sub_pd(rsum, d);
    const __m512d half_overlap = _mm512_mul_pd(half, overlap);
    const __m512d arm_a = _mm512_sub_pd(a(K.radius), half_overlap);
    const __m512d arm_b = _mm512_sub_pd(b(K.radius), half_overlap);
    const __m512d along = _mm512_mul_pd(_mm512_sub_pd(b(vy), a(vy)), nx);
    const __m512d across = _mm512_mul_pd(_mm512_sub_pd(b(vx), a(vx)), ny);
    const __m512d slide = _mm512_mul_pd(
        _mm512_sub_pd(_mm512_sub_pd(_mm512_sub_pd(along, across), _mm512_mul_pd(b(om), arm_b)),
                      _mm512_mul_pd(a(om), arm_a)),
        dt);
    // linear_contact: nothing when the overlap is not positive (a NaN goes on, as there);
    // Coulomb limit on the shear.
    const __mmask8 pressed = touching & _mm512_cmp_pd_mask(overlap, zero, _CMP_NLE_UQ);
    const __m512d ks = uniform_values(K.ks, k);
    const __m512d fn = _mm512_maskz_mul_pd(pressed, uniform_values(K.kn, k), overlap);
    const __m512d trial =
        _mm512_maskz_add_pd(pressed, _mm512_loadu_pd(C.fs.data() + k), _mm512_mul_pd(ks, slide));
    const __m512d limit = _mm512_mul_pd(uniform_values(K.friction, k), fn);
    const __mmask8 sliding = pressed & _mm512_cmp_pd_mask(_mm512_abs_pd(trial), limit, _CMP_GT_OQ);
    // copysign(limit, trial)
    const __m512d limited =
        _mm512_or_pd(_mm512_andnot_pd(sign_bit, limit), _mm512_and_pd(sign_bit, trial));
    const __m512d slip = _mm512_maskz_div_pd(
        sliding, _mm512_mul_pd(_mm512_abs_pd(_mm512_sub_pd(trial, limited)), limit), ks);
    const __m512d fs = _mm512_mask_blend_pd(sliding, trial, limited);
    _mm512_storeu_pd(C.fn.data() + k, fn);
    _mm512_storeu_pd(C.fs.data() + k, fs);
    // Most pairs stick: only lanes with slip work touch that array.
    const __mmask8 slipped = _mm512_cmp_pd_mask(slip, zero, _CMP_NEQ_UQ);
    if (slipped) {
      double* s = C.slip_work.data() + k;
      _mm512_mask_storeu_pd(s, slipped, _mm512_add_pd(_mm512_maskz_loadu_pd(slipped, s), slip));
    }
    // Compression pushes i away from j (along -n).
    const __m512d minus_fn = _mm512_xor_pd(fn, sign_bit);
    store_pair_forces(
        K.force + k,
        _mm512_maskz_sub_pd(touching, _mm512_mul_pd(minus_fn, nx), _mm512_mul_pd(fs, ny)),
        _mm512_maskz_add_pd(touching, _mm512_mul_pd(minus_fn, ny), _mm512_mul_pd(fs, nx)),
        _mm512_maskz_mul_pd(touching, arm_a, fs), _mm512_maskz_mul_pd(touching, arm_b, fs));
  }
  tail(k, end);
}

}  // namespace demdfn::detail

#pragma GCC diagnostic pop
#endif
