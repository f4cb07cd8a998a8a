// The disk-disk contact loop (contact_loop of step_loops.hpp) for the linear contact law,
// written with AVX2 intrinsics for the AVX2 path (step_kernels_avx2.cpp): 4 pairs a block,
// computed together with the results selected by lane masks, as the AVX-512 loop
// (contact_loop_avx512.hpp) does with 8. (Samples with smooth joints run the portable loop.)
//
// Why: the portable loop branches on each pair (apart or touching, sliding or not), so the
// compiler leaves it scalar.
//
// Every value is formed by the same operations as in the portable loop and linear_contact
// (contact/linear_contact_law.hpp), so every result has the same bits; a test compares them.
#pragma once
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "contact/contact_list.hpp"
#include "solver/kernels/pair_blocks_avx2.hpp"

// GCC 12 warns that the intrinsics' own undefined vectors may be used uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace demdfn {
namespace {

// Contacts [begin, end) in blocks of 4 (the rest by `tail`, the portable loop).
template <class Kernel, class Tail>
void contact_loop_avx2(const Kernel& K, std::size_t begin, std::size_t end, Tail tail) {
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
  const __m256d dt = _mm256_set1_pd(K.dt), half = _mm256_set1_pd(0.5);
  const __m256d zero = _mm256_setzero_pd(), sign_bit = _mm256_set1_pd(-0.0);
  std::size_t k = begin;
  auto block = [&](const auto& a, const auto& b) {
    const __m256d dx = _mm256_sub_pd(b(x), a(x)), dy = _mm256_sub_pd(b(y), a(y));
    const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    const __m256d rsum = uniform_values4(touch, k);
    // Apart pairs (d2 >= rsum^2; a NaN touches, as there) lose their history, exert nothing.
    const __m256d touching = _mm256_cmp_pd(d2, _mm256_mul_pd(rsum, rsum), _CMP_NGE_UQ);
    const __m256d d = _mm256_sqrt_pd(d2);
    const __m256d nx = _mm256_div_pd(dx, d), ny = _mm256_div_pd(dy, d);
    const __m256d overlap = _mm256_sub_pd(rsum, d);
    const __m256d half_overlap = _mm256_mul_pd(half, overlap);
    const __m256d arm_a = _mm256_sub_pd(a(radius), half_overlap);
    const __m256d arm_b = _mm256_sub_pd(b(radius), half_overlap);
    const __m256d along = _mm256_mul_pd(_mm256_sub_pd(b(vy), a(vy)), nx);
    const __m256d across = _mm256_mul_pd(_mm256_sub_pd(b(vx), a(vx)), ny);
    const __m256d slide = _mm256_mul_pd(
        _mm256_sub_pd(_mm256_sub_pd(_mm256_sub_pd(along, across), _mm256_mul_pd(b(om), arm_b)),
                      _mm256_mul_pd(a(om), arm_a)),
        dt);
    // linear_contact: nothing when the overlap is not positive (a NaN goes on, as there);
    // Coulomb limit on the shear.
    const __m256d pressed = _mm256_and_pd(touching, _mm256_cmp_pd(overlap, zero, _CMP_NLE_UQ));
    const __m256d ks = uniform_values4(ks_of, k);
    const __m256d fn = _mm256_and_pd(pressed, _mm256_mul_pd(uniform_values4(kn, k), overlap));
    const __m256d trial = _mm256_and_pd(
        pressed, _mm256_add_pd(_mm256_loadu_pd(fs_arr + k), _mm256_mul_pd(ks, slide)));
    const __m256d limit = _mm256_mul_pd(uniform_values4(friction, k), fn);
    const __m256d sliding = _mm256_and_pd(pressed, _mm256_cmp_pd(abs4(trial), limit, _CMP_GT_OQ));
    // copysign(limit, trial)
    const __m256d limited =
        _mm256_or_pd(_mm256_andnot_pd(sign_bit, limit), _mm256_and_pd(sign_bit, trial));
    const __m256d slip = _mm256_and_pd(
        sliding, _mm256_div_pd(_mm256_mul_pd(abs4(_mm256_sub_pd(trial, limited)), limit), ks));
    const __m256d fs = _mm256_blendv_pd(trial, limited, sliding);
    _mm256_storeu_pd(fn_arr + k, fn);
    _mm256_storeu_pd(fs_arr + k, fs);
    // Most pairs stick: only blocks with slip work touch that array.
    const __m256d slipped = _mm256_cmp_pd(slip, zero, _CMP_NEQ_UQ);
    if (_mm256_movemask_pd(slipped)) {
      double* s = slip_arr + k;
      const __m256d old = _mm256_loadu_pd(s);
      _mm256_storeu_pd(s, _mm256_blendv_pd(old, _mm256_add_pd(old, slip), slipped));
    }
    // Compression pushes i away from j (along -n).
    const __m256d minus_fn = _mm256_xor_pd(fn, sign_bit);
    store_pair_forces4(
        out + k,
        _mm256_and_pd(touching, _mm256_sub_pd(_mm256_mul_pd(minus_fn, nx), _mm256_mul_pd(fs, ny))),
        _mm256_and_pd(touching, _mm256_add_pd(_mm256_mul_pd(minus_fn, ny), _mm256_mul_pd(fs, nx))),
        _mm256_and_pd(touching, _mm256_mul_pd(arm_a, fs)),
        _mm256_and_pd(touching, _mm256_mul_pd(arm_b, fs)));
  };
  for (; k + 4 <= end; k += 4) with_end_fetches(ci + k, cj + k, disk_count, block);
  tail(k, end);
}

}  // namespace
}  // namespace demdfn

#pragma GCC diagnostic pop
