// The motion loop (motion_loop of step_loops.hpp) in blocks of L::lanes disks, for the AVX2 and
// AVX-512 paths (vector_traits_<set>.hpp).
//
// Why: the compiler vectorizes the portable loop, but with AVX2's 16 registers its unrolled
// loop keeps spilling (a third of its instructions were register moves), and it turns each
// disk's fixity byte into three doubles through several conversions; the AVX2 motion stage
// took 1.7x the AVX-512 one's time at the paper size. Here a block's three fixity masks come
// from one load of the bytes.
//
// The arithmetic is the portable loop's, operation for operation, so every result has the
// same bits; the maxima are exact whatever the order. A test compares them.
#pragma once
#include <immintrin.h>  // the _CMP_* predicates

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "particles/particle_store.hpp"
#include "solver/kernels/pair_blocks.hpp"
#include "solver/kernels/step_loops.hpp"

namespace demdfn {
namespace {

template <class L, class Constants>
MotionMaxima motion_loop_blocks(const MotionKernel& K, const Constants C, std::size_t begin,
                                std::size_t end) {
  using V = typename L::V;
  using Mask = typename L::Mask;
  double* __restrict x = K.x;
  double* __restrict y = K.y;
  double* __restrict th = K.theta;
  double* __restrict vx = K.vx;
  double* __restrict vy = K.vy;
  double* __restrict om = K.omega;
  double* __restrict dwork = K.damping_work;
  const double* __restrict fx = K.fx;
  const double* __restrict fy = K.fy;
  const double* __restrict tq = K.torque;
  const std::uint8_t* __restrict fixed = K.fixed;
  const double* __restrict xr = K.x_ref;
  const double* __restrict yr = K.y_ref;
  const V dt = L::set1(K.dt), dt2 = L::set1(K.dt * K.dt), alpha = L::set1(K.alpha);
  const V zero = L::zero(), one = L::set1(1.0), minus_one = L::set1(-1.0);
  const V half = L::set1(0.5), infinity = L::set1(std::numeric_limits<double>::infinity());
  // f - alpha |f| sign(v), sign(v) in {-1, 0, 1} as (v > 0) - (v < 0) (NaN: 0).
  auto damped = [&](V f, V v) {
    const V sign =
        L::blend(L::template compare<_CMP_LT_OQ>(v, zero),
                 L::zero_unless(L::template compare<_CMP_GT_OQ>(v, zero), one), minus_one);
    return f - alpha * L::abs(f) * sign;
  };
  V max_disp2 = zero, max_ratio2 = zero;
  std::size_t p = begin;
  for (; p + L::lanes <= end; p += L::lanes) {
    // A prescribed degree of freedom (grip) keeps its velocity: its acceleration is masked.
    const V free_x = L::zero_unless(L::bits_clear(fixed + p, kFixX), one);
    const V free_y = L::zero_unless(L::bits_clear(fixed + p, kFixY), one);
    const V free_r = L::zero_unless(L::bits_clear(fixed + p, kFixRotation), one);
    const V fx_p = L::load(fx + p), fy_p = L::load(fy + p), tq_p = L::load(tq + p);
    const V vx_p = L::load(vx + p), vy_p = L::load(vy + p), om_p = L::load(om + p);
    const V gx = damped(fx_p, vx_p) * free_x;
    const V gy = damped(fy_p, vy_p) * free_y;
    const V gt = damped(tq_p, om_p) * free_r;
    const V im = pair_values<L>(C.inv_mass, p);
    const V vx_new = vx_p + gx * im * dt;
    const V vy_new = vy_p + gy * im * dt;
    const V om_new = om_p + gt * pair_values<L>(C.inv_inertia, p) * dt;
    // Work of the damping forces over the step, with the step's mean velocity.
    L::store(dwork + p, L::load(dwork + p) - ((gx - fx_p * free_x) * (vx_p + vx_new) +
                                              (gy - fy_p * free_y) * (vy_p + vy_new) +
                                              (gt - tq_p * free_r) * (om_p + om_new)) *
                                                 half * dt);
    L::store(vx + p, vx_new);
    L::store(vy + p, vy_new);
    L::store(om + p, om_new);
    const V x_new = L::load(x + p) + vx_new * dt, y_new = L::load(y + p) + vy_new * dt;
    L::store(x + p, x_new);
    L::store(y + p, y_new);
    L::store(th + p, L::load(th + p) + om_new * dt);
    const V ddx = x_new - L::load(xr + p), ddy = y_new - L::load(yr + p);
    // max(v, m) keeps m where v is NaN, as std::max(m, v) does.
    max_disp2 = L::max(ddx * ddx + ddy * ddy, max_disp2);
    const V r = pair_values<L>(C.radius, p);
    const V ratio2 = (vx_new * vx_new + vy_new * vy_new) * dt2 / (r * r);
    // NaN compares false: make it the largest ratio so the guard sees it.
    const Mask is_number = L::template compare<_CMP_EQ_OQ>(ratio2, ratio2);
    max_ratio2 = L::max(L::blend(is_number, infinity, ratio2), max_ratio2);
  }
  MotionMaxima m = motion_loop(K, C, p, end);
  m.displacement2 = std::max(m.displacement2, L::max_lane(max_disp2));
  m.step_ratio2 = std::max(m.step_ratio2, L::max_lane(max_ratio2));
  return m;
}

// The motion kernel of a path with lanes L (step_kernels.hpp's contract).
template <class L>
MotionMaxima motion_kernel_of(const MotionKernel& K, std::size_t begin, std::size_t end) {
  if (begin >= end) return {};
  return with_disk_constants(
      K, [&](auto constants) { return motion_loop_blocks<L>(K, constants, begin, end); });
}

}  // namespace
}  // namespace demdfn
