// The bond loop (bond_loop of step_loops.hpp) in blocks of L::lanes bonds, for the AVX2 and
// AVX-512 paths (vector_traits_<set>.hpp), the ends read from windows of consecutive disks
// (pair_blocks.hpp).
//
// Why: the compiler's vectorized loop reads the two ends of a block with 10 gathers (x, y, vx,
// vy, omega at each end), which out of cache dominate the step and on AMD cores are slow even
// in cache; the windows halved the AVX-512 bond loop's time at 10^6 disks, and without
// AVX-512 the portable bond loop took 40 % of a real run.
//
// The arithmetic is the portable loop's, operation for operation (no fused multiply-add: the
// build uses -ffp-contract=off), so every result has the same bits; a test compares them. The
// fields a bond that is not intact keeps are left as they are (L::store_where).
#pragma once
#include <immintrin.h>  // the _CMP_* predicates

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "bonds/bond_store.hpp"
#include "bonds/parallel_bond_law.hpp"
#include "core/uniform_array.hpp"
#include "solver/kernels/pair_blocks.hpp"
#include "solver/kernels/step_loops.hpp"

namespace demdfn {
namespace {

// Bonds [begin, end) in blocks (the rest by `tail`, the portable loop), the force records
// written with non-temporal stores where Streamed (streams_records). Same contract and same
// bits as bond_loop.
template <class L, bool Streamed, bool Tabled, class Constants, class Rest, class Tail>
std::uint64_t bond_loop_blocks(const BondKernel& K, const PairBlockWindows* __restrict table,
                               const Constants C, const Rest rest, std::size_t begin,
                               std::size_t end, Tail tail) {
  static_assert(sizeof(BondState) == 1 && sizeof(PairForce) == 4 * sizeof(double));
  using V = typename L::V;
  using Mask = typename L::Mask;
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
  const V dt = L::set1(K.dt), tan_friction = L::set1(K.tan_friction);
  const V half = L::set1(0.5), one = L::set1(1.0);
  // Three passes over up to kChunk blocks: the ends of each block (fetched, differences),
  // the root and the division of each, then the rest of the geometry and the law of each. In
  // one pass a block's chain of dependent operations (fetch, root, division, slide, failure)
  // outlasted the out-of-order window that overlaps it with the next block; with the roots in
  // a pass of their own the divider is kept busy with independent work, which matters most
  // where a vector holds 4 lanes (AVX2). The values pass through an L1 buffer unchanged, so
  // the bits are the one-pass loop's.
  struct Ends {
    V dx, dy, dvx, dvy, om_a, om_b, ra, rb;  // ra, rb: radii read per disk
  };
  // A radius shared by every disk stays in a register instead of passing through the buffer.
  constexpr bool kSharedRadius = std::is_same_v<decltype(C.radius), double>;
  const V shared_radius = [&] {
    if constexpr (kSharedRadius) return L::set1(C.radius);
    return L::zero();
  }();
  struct Root {
    V d, inv_d;
  };
  constexpr std::size_t kChunk = 16;
  Ends ends[kChunk];
  Root roots[kChunk];
  std::uint64_t broken = 0;
  std::size_t k = begin;
  while (k + L::lanes <= end) {
    const std::size_t blocks = std::min(kChunk, (end - k) / L::lanes);
    const PairBlockWindows* const chunk_table = Tabled ? table + (k - begin) / L::lanes : nullptr;
    for (std::size_t n = 0; n < blocks; ++n) {
      const std::size_t kn = k + n * L::lanes;
      auto fetch = [&](const auto& a, const auto& b) {
        const V dx = b(x) - a(x), dy = b(y) - a(y);
        Ends& e = ends[n];
        e.dx = dx;
        e.dy = dy;
        e.dvx = b(vx) - a(vx);
        e.dvy = b(vy) - a(vy);
        e.om_a = a(om);
        e.om_b = b(om);
        if constexpr (!kSharedRadius) {
          e.ra = disk_values<L>(C.radius, a);
          e.rb = disk_values<L>(C.radius, b);
        }
        roots[n].d = dx * dx + dy * dy;
      };
      if constexpr (Tabled)
        with_table_fetches<L>(chunk_table[n], bi + kn, bj + kn, fetch);
      else
        with_end_fetches<L>(bi + kn, bj + kn, disk_count, fetch);
    }
    for (std::size_t n = 0; n < blocks; ++n) {
      const V d = L::sqrt(roots[n].d);
      roots[n] = {d, one / d};
    }
    for (std::size_t n = 0; n < blocks; ++n, k += L::lanes) {
      const Ends& e = ends[n];
      const V d = roots[n].d, inv_d = roots[n].inv_d;
      const V nx = e.dx * inv_d, ny = e.dy * inv_d;
      const V ra = kSharedRadius ? shared_radius : e.ra, rb = kSharedRadius ? shared_radius : e.rb;
      const V half_gap = half * (d - ra - rb);
      const V arm_a = ra + half_gap, arm_b = rb + half_gap;
      const V slide = (e.dvy * nx - e.dvx * ny - e.om_b * arm_b - e.om_a * arm_a) * dt;
      const V turn = (e.om_b - e.om_a) * dt;
      const Mask was_intact = L::bytes_equal(reinterpret_cast<const std::uint8_t*>(state + k),
                                             static_cast<std::uint8_t>(BondState::intact));
      // parallel_bond_update
      const V fn_old = L::load(fn_arr + k), fs_old = L::load(fs_arr + k);
      const V moment_old = L::load(mo_arr + k);
      const V fn = pair_values<L>(C.kn, k) * (d - pair_values<L>(rest, k));
      const V fs = fs_old + pair_values<L>(C.ks, k) * slide;
      const V moment = moment_old + pair_values<L>(C.kb, k) * turn;
      // parallel_bond_failure, as lane masks: a bond holds unless it fails in tension or shear.
      const Mask tension =
          L::template compare<_CMP_GE_OQ>(fn + L::abs(moment) * pair_values<L>(C.moment_factor, k),
                                          pair_values<L>(C.tension_limit, k));
      const V shear_strength = pair_values<L>(C.shear_limit, k) - fn * tan_friction;
      const Mask shear = L::template compare<_CMP_GE_OQ>(L::abs(fs), shear_strength);
      const Mask holds = L::and_not(L::mask_or(tension, shear), was_intact);
      L::store_where(fn_arr + k, was_intact, fn, fn_old);
      L::store_where(fs_arr + k, was_intact, fs, fs_old);
      L::store_where(mo_arr + k, was_intact, moment, moment_old);
      if (const unsigned failed = L::bits(L::and_not(holds, was_intact))) {
        // Rare: the mode of each, one by one.
        broken += static_cast<std::uint64_t>(__builtin_popcount(failed));
        for (int l = 0; l < L::lanes; ++l)
          if ((failed >> l) & 1u)
            state[k + l] = parallel_bond_failure({fn_arr[k + l], fs_arr[k + l], mo_arr[k + l]},
                                                 constant_of(C.tension_limit, k + l),
                                                 constant_of(C.moment_factor, k + l),
                                                 constant_of(C.shear_limit, k + l), K.tan_friction);
      }
      L::template store_pair_forces<Streamed>(out + k, L::zero_unless(holds, fn * nx - fs * ny),
                                              L::zero_unless(holds, fn * ny + fs * nx),
                                              L::zero_unless(holds, arm_a * fs + moment),
                                              L::zero_unless(holds, arm_b * fs - moment));
    }
  }
  if constexpr (Streamed) _mm_sfence();
  return broken + tail(k, end);
}

// The bond kernel of a path with lanes L (step_kernels.hpp's contract): blocks, the rest by
// the portable loop. Models with fewer disks than a block has lanes run the portable loop (a
// block's windows of consecutive disks would not fit).
template <class L>
std::uint64_t bond_kernel_of(const BondKernel& K, std::size_t begin, std::size_t end) {
  if (begin >= end) return 0;
  return with_bond_constants(K, [&](auto constants, auto rest) -> std::uint64_t {
    auto tail = [&](std::size_t tail_begin, std::size_t e) {
      return bond_loop(K, constants, rest, tail_begin, e);
    };
    if (K.disks.count < L::lanes) return tail(begin, end);
    const bool streamed = streams_records<L>(K.stream_forces, K.force + begin);
    if (const PairBlockWindows* table = blocks_of<L>(K.blocks, K.disks.count, begin, end))
      return streamed
                 ? bond_loop_blocks<L, true, true>(K, table, constants, rest, begin, end, tail)
                 : bond_loop_blocks<L, false, true>(K, table, constants, rest, begin, end, tail);
    return streamed
               ? bond_loop_blocks<L, true, false>(K, nullptr, constants, rest, begin, end, tail)
               : bond_loop_blocks<L, false, false>(K, nullptr, constants, rest, begin, end, tail);
  });
}

}  // namespace
}  // namespace demdfn
