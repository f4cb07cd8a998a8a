// The disk-disk contact loop (contact_loop of step_loops.hpp) for the linear contact law in
// blocks of L::lanes pairs, for the AVX2 and AVX-512 paths (vector_traits_<set>.hpp): all
// pairs of a block are computed and the results selected by lane masks, the ends read from
// windows of consecutive disks (pair_blocks.hpp). (Samples with smooth joints run the
// portable loop, which branches per contact kind.)
//
// Why: the portable loop branches on each pair (apart or touching, sliding or not), so the
// compiler leaves it scalar; at 10^6 unbonded contacts it took most of a step.
//
// Every value is formed by the same operations as in the portable loop and linear_contact
// (contact/linear_contact_law.hpp), so every result has the same bits; a test compares them.
#pragma once
#include <immintrin.h>  // the _CMP_* predicates

#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "contact/contact_list.hpp"
#include "solver/kernels/pair_blocks.hpp"
#include "solver/kernels/step_loops.hpp"

namespace demdfn {
namespace {

// Contacts [begin, end) in blocks (the rest by `tail`, the portable loop), the force records
// written with non-temporal stores where Streamed (streams_records).
template <class L, bool Streamed, class Tail>
void contact_loop_blocks(const ContactKernel& K, std::size_t begin, std::size_t end, Tail tail) {
  using V = typename L::V;
  using Mask = typename L::Mask;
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
  const V dt = L::set1(K.dt), half = L::set1(0.5), zero = L::zero();
  std::size_t k = begin;
  auto block = [&](const auto& a, const auto& b) {
    const V dx = b(x) - a(x), dy = b(y) - a(y);
    const V d2 = dx * dx + dy * dy;
    const V rsum = uniform_values<L>(touch, k);
    // Apart pairs (d2 >= rsum^2; a NaN touches, as there) lose their history, exert nothing.
    const Mask touching = L::template compare<_CMP_NGE_UQ>(d2, rsum * rsum);
    const V d = L::sqrt(d2);
    const V nx = dx / d, ny = dy / d;
    const V overlap = rsum - d;
    const V half_overlap = half * overlap;
    const V arm_a = a(radius) - half_overlap, arm_b = b(radius) - half_overlap;
    const V slide =
        ((b(vy) - a(vy)) * nx - (b(vx) - a(vx)) * ny - b(om) * arm_b - a(om) * arm_a) * dt;
    // linear_contact: nothing when the overlap is not positive (a NaN goes on, as there);
    // Coulomb limit on the shear.
    const Mask pressed = L::mask_and(touching, L::template compare<_CMP_NLE_UQ>(overlap, zero));
    const V ks = uniform_values<L>(ks_of, k);
    const V fn = L::zero_unless(pressed, uniform_values<L>(kn, k) * overlap);
    const V trial = L::zero_unless(pressed, L::load(fs_arr + k) + ks * slide);
    const V limit = uniform_values<L>(friction, k) * fn;
    const Mask sliding =
        L::mask_and(pressed, L::template compare<_CMP_GT_OQ>(L::abs(trial), limit));
    const V limited = L::copysign(limit, trial);
    const V slip = L::zero_unless(sliding, L::abs(trial - limited) * limit / ks);
    const V fs = L::blend(sliding, trial, limited);
    L::store(fn_arr + k, fn);
    L::store(fs_arr + k, fs);
    // Most pairs stick: only blocks with slip work touch that array.
    const Mask slipped = L::template compare<_CMP_NEQ_UQ>(slip, zero);
    if (L::bits(slipped)) L::add_where(slip_arr + k, slipped, slip);
    // Compression pushes i away from j (along -n).
    const V minus_fn = L::negate(fn);
    L::template store_pair_forces<Streamed>(
        out + k, L::zero_unless(touching, minus_fn * nx - fs * ny),
        L::zero_unless(touching, minus_fn * ny + fs * nx), L::zero_unless(touching, arm_a * fs),
        L::zero_unless(touching, arm_b * fs));
  };
  for (; k + L::lanes <= end; k += L::lanes) with_end_fetches<L>(ci + k, cj + k, disk_count, block);
  if constexpr (Streamed) _mm_sfence();
  tail(k, end);
}

// The contact kernel of a path with lanes L (step_kernels.hpp's contract), as bond_kernel_of.
// Smooth joints run the portable loop.
template <class L>
void contact_kernel_of(const ContactKernel& K, std::size_t begin, std::size_t end,
                       bool smooth_joints) {
  if (smooth_joints) return contact_loop<true>(K, begin, end);
  auto tail = [&](std::size_t tail_begin, std::size_t e) { contact_loop<false>(K, tail_begin, e); };
  if (K.disks.count < L::lanes) return tail(begin, end);
  if (streams_records<L>(K.stream_forces, K.force + begin))
    return contact_loop_blocks<L, true>(K, begin, end, tail);
  contact_loop_blocks<L, false>(K, begin, end, tail);
}

}  // namespace
}  // namespace demdfn
