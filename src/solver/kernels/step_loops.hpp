// The portable loops of the step's kernels (solver/kernels/step_kernels.hpp): the plain
// reading of the laws, and the reference every other path must reproduce bit for bit. Each
// kernel translation unit includes them and compiles them with its own instruction set (the
// wider paths run them for what their intrinsics do not cover, and the motion loop, which the
// compiler vectorizes well, as it is).
//
// Everything here has internal linkage (an unnamed namespace): the translation units are
// compiled with different instruction sets, and an inline function or template instance with
// external linkage would be emitted by each and merged by the linker into one copy, which
// could then be an AVX-512 copy run by the portable path on a processor without AVX-512.
//
// The bond and motion loops are written without branches on the data (every item is
// computed, results are selected), so that the compiler can vectorize them; the selected
// values are the same bits the branching code produced, so results do not change.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "bonds/bond_store.hpp"
#include "bonds/parallel_bond_law.hpp"
#include "contact/contact_list.hpp"
#include "contact/linear_contact_law.hpp"
#include "contact/smooth_joint_law.hpp"
#include "core/incidence.hpp"
#include "core/uniform_array.hpp"
#include "particles/particle_store.hpp"
#include "solver/kernels/gather_parts.hpp"
#include "solver/kernels/step_kernels.hpp"

namespace demdfn {
namespace {  // internal linkage: see above

// The stiffnesses and strengths of BondKernel and the disk radii, read per item (plain
// arrays: contiguous vector loads) ...
template <class Value>
struct BondConstants {
  Value kn, ks, kb, tension_limit, moment_factor, shear_limit;
  Value radius;  // of the disks, by particle index
};
// ... or held in registers when every item has the same bits (masks 0; constant_of reads
// either). The rest length is chosen apart: in a packing it differs between bonds by a few ulps.

template <class Constants, class Rest>
std::uint64_t bond_loop(const BondKernel& K, const Constants C, const Rest rest, std::size_t begin,
                        std::size_t end) {
  const double* __restrict x = K.disks.x;
  const double* __restrict y = K.disks.y;
  const double* __restrict vx = K.disks.vx;
  const double* __restrict vy = K.disks.vy;
  const double* __restrict om = K.disks.omega;
  const std::int32_t* __restrict bi = K.i;
  const std::int32_t* __restrict bj = K.j;
  double* __restrict fn_arr = K.fn;
  double* __restrict fs_arr = K.fs;
  double* __restrict mo_arr = K.moment;
  BondState* __restrict state = K.state;
  PairForce* __restrict out = K.force;
  const double dt = K.dt;
  const double tan_friction = K.tan_friction;
  std::uint64_t broken = 0;
#pragma omp simd reduction(+ : broken)
  for (std::size_t k = begin; k < end; ++k) {
    // Every bond is computed; a bond that was not intact keeps its forces, its state and its
    // (zero) force slot, so the values of its lanes are discarded.
    const bool was_intact = state[k] == BondState::intact;
    const std::int32_t a = bi[k], b = bj[k];
    const double dx = x[b] - x[a], dy = y[b] - y[a];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;
    // Arms from the centres to the bond's mid-plane; the shear acts there.
    const double ra = constant_of(C.radius, a), rb = constant_of(C.radius, b);
    const double half_gap = 0.5 * (d - ra - rb);
    const double arm_a = ra + half_gap, arm_b = rb + half_gap;
    const double slide =
        ((vy[b] - vy[a]) * nx - (vx[b] - vx[a]) * ny - om[b] * arm_b - om[a] * arm_a) * dt;
    const ParallelBondForces f = parallel_bond_update(
        constant_of(C.kn, k), constant_of(C.ks, k), constant_of(C.kb, k), d - constant_of(rest, k),
        fs_arr[k], mo_arr[k], slide, (om[b] - om[a]) * dt);
    const BondState s =
        parallel_bond_failure(f, constant_of(C.tension_limit, k), constant_of(C.moment_factor, k),
                              constant_of(C.shear_limit, k), tan_friction);
    const bool holds = was_intact && s == BondState::intact;
    broken += (was_intact && !holds) ? 1u : 0u;
    if (was_intact) {  // masked stores
      fn_arr[k] = f.fn;
      fs_arr[k] = f.fs;
      mo_arr[k] = f.moment;
    }
    if (was_intact && !holds) state[k] = s;  // rare: the state array is only read
    PairForce& g = out[k];
    g.fx = holds ? f.fn * nx - f.fs * ny : 0.0;
    g.fy = holds ? f.fn * ny + f.fs * nx : 0.0;
    g.torque_i = holds ? arm_a * f.fs + f.moment : 0.0;
    g.torque_j = holds ? arm_b * f.fs - f.moment : 0.0;
  }
  return broken;
}

// Runs loop(constants, rest) with the bond constants and disk radii held in registers when
// every item shares them (masks 0), else read per item; the rest length apart (see above).
template <class Loop>
std::uint64_t with_bond_constants(const BondKernel& K, Loop loop) {
  const bool shared = (K.kn.mask | K.ks.mask | K.kb.mask | K.tension_limit.mask |
                       K.moment_factor.mask | K.shear_limit.mask | K.radius.mask) == 0;
  auto with_rest = [&](auto rest) {
    if (shared)
      return loop(
          BondConstants<double>{K.kn.data[0], K.ks.data[0], K.kb.data[0], K.tension_limit.data[0],
                                K.moment_factor.data[0], K.shear_limit.data[0], K.radius.data[0]},
          rest);
    return loop(
        BondConstants<const double*>{K.kn.data, K.ks.data, K.kb.data, K.tension_limit.data,
                                     K.moment_factor.data, K.shear_limit.data, K.radius.data},
        rest);
  };
  return K.rest.mask == 0 ? with_rest(K.rest.data[0]) : with_rest(K.rest.data);
}

template <bool SmoothJoints>
void contact_loop(const ContactKernel& K, std::size_t begin, std::size_t end) {
  const double* __restrict x = K.disks.x;
  const double* __restrict y = K.disks.y;
  const double* __restrict vx = K.disks.vx;
  const double* __restrict vy = K.disks.vy;
  const double* __restrict om = K.disks.omega;
  const double* __restrict r = K.radius;
  ContactList& C = *K.contacts;
  const std::int32_t* __restrict ci = C.i.data();
  const std::int32_t* __restrict cj = C.j.data();
  double* __restrict fn_arr = C.fn.data();
  double* __restrict fs_arr = C.fs.data();
  double* __restrict slip_arr = C.slip_work.data();
  PairForce* __restrict out = K.force;
  const double dt = K.dt;
  for (std::size_t k = begin; k < end; ++k) {
    const std::int32_t a = ci[k], b = cj[k];
    const double dx = x[b] - x[a], dy = y[b] - y[a];
    const double d2 = dx * dx + dy * dy;
    const double rsum = K.touch[k];
    if (d2 >= rsum * rsum) {
      fn_arr[k] = fs_arr[k] = 0.0;  // apart: the shear history is lost
      if constexpr (SmoothJoints) C.dilation[k] = 0.0;
      out[k] = PairForce{};
      continue;
    }
    const double d = std::sqrt(d2);
    const double nx = dx / d, ny = dy / d;
    const double overlap = rsum - d;
    const double arm_a = r[a] - 0.5 * overlap, arm_b = r[b] - 0.5 * overlap;
    if constexpr (SmoothJoints) {
      if (C.kind[k] == ContactKind::joint) {
        // Forces in the joint's frame, through the disk centres: the joint's displacements are
        // those of the centres, so a lever arm would let it work on rotations that no strain
        // energy accounts for (and a compression run then diverged).
        const double jx = C.joint_nx[k], jy = C.joint_ny[k];
        const double tx = -jy, ty = jx;
        const double closure = C.joint_touch[k] - (dx * jx + dy * jy);
        const double du = ((vx[b] - vx[a]) * tx + (vy[b] - vy[a]) * ty) * dt;
        const SmoothJointResult c = smooth_joint(closure, K.kn[k], K.ks[k], K.friction[k],
                                                 K.tan_dilation, fs_arr[k], C.dilation[k], du);
        fn_arr[k] = c.fn;
        fs_arr[k] = c.fs;
        C.dilation[k] = c.dilation;
        slip_arr[k] += c.slip_work;
        out[k] = PairForce{-c.fn * jx + c.fs * tx, -c.fn * jy + c.fs * ty, 0.0, 0.0};  // on i
        continue;
      }
    }
    const double slide =
        ((vy[b] - vy[a]) * nx - (vx[b] - vx[a]) * ny - om[b] * arm_b - om[a] * arm_a) * dt;
    const LinearContactResult c =
        linear_contact(overlap, K.kn[k], K.ks[k], K.friction[k], fs_arr[k], slide);
    fn_arr[k] = c.fn;
    fs_arr[k] = c.fs;
    // Most pairs stick: adding their zero slip would change nothing but stream the array.
    if (c.slip_work != 0.0) slip_arr[k] += c.slip_work;
    // Compression pushes i away from j (along -n).
    out[k] = PairForce{-c.fn * nx - c.fs * ny, -c.fn * ny + c.fs * nx, arm_a * c.fs, arm_b * c.fs};
  }
}

inline void gather_loop(const GatherKernel& K, std::size_t begin, std::size_t end) {
  const std::uint32_t* __restrict b_off = K.bonds ? K.bonds->offsets.data() : nullptr;
  const std::uint32_t* __restrict b_ent = K.bonds ? K.bonds->entries.data() : nullptr;
  const std::uint32_t* __restrict c_off = K.contacts ? K.contacts->offsets.data() : nullptr;
  const std::uint32_t* __restrict c_ent = K.contacts ? K.contacts->entries.data() : nullptr;
  const std::uint32_t* __restrict w_off = K.walls ? K.walls->offsets.data() : nullptr;
  const std::uint32_t* __restrict w_ent = K.walls ? K.walls->entries.data() : nullptr;
  const PairForce* __restrict bf = K.bond_force;
  const PairForce* __restrict cf = K.contact_force;
  double* __restrict out_fx = K.fx;
  double* __restrict out_fy = K.fy;
  double* __restrict out_tq = K.torque;
  auto add = [](const PairForce& g, std::uint32_t entry, double& fx, double& fy, double& tq) {
    const double sign = (entry & 1u) ? -1.0 : 1.0;
    fx += sign * g.fx;
    fy += sign * g.fy;
    tq += (entry & 1u) ? g.torque_j : g.torque_i;
  };
  for (std::size_t p = begin; p < end; ++p) {
    double fx = 0.0, fy = 0.0, tq = 0.0;
    if (b_off) {
      prefetch_pair_records(b_off, b_ent, bf, p, end);
      for (std::uint32_t e = b_off[p]; e < b_off[p + 1]; ++e) {
        const std::uint32_t entry = b_ent[e];
        add(bf[entry >> 1], entry, fx, fy, tq);
      }
    }
    if (c_off) {
      prefetch_pair_records(c_off, c_ent, cf, p, end);
      for (std::uint32_t e = c_off[p]; e < c_off[p + 1]; ++e)
        add(cf[c_ent[e] >> 1], c_ent[e], fx, fy, tq);
    }
    if (w_off) add_wall_forces(w_off, w_ent, K.wall_fx, K.wall_fy, K.wall_torque, p, fx, fy, tq);
    out_fx[p] = fx;
    out_fy[p] = fy;
    out_tq[p] = tq;
  }
}

template <class Value>
struct DiskConstants {
  Value inv_mass, inv_inertia, radius;
};

template <class Constants>
MotionMaxima motion_loop(const MotionKernel& K, const Constants C, std::size_t begin,
                         std::size_t end) {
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
  const double dt = K.dt;
  const double alpha = K.alpha;
  // Local non-viscous damping (PFC): F_d = -alpha |F| sign(v) per degree of freedom,
  // with v the mid-step velocity carried from the previous step.
  auto damped = [alpha](double f, double v) {
    return f - alpha * std::abs(f) * static_cast<double>((v > 0.0) - (v < 0.0));
  };
  double max_disp2 = 0.0;
  double max_ratio2 = 0.0;
#pragma omp simd reduction(max : max_disp2, max_ratio2)
  for (std::size_t p = begin; p < end; ++p) {
    // A prescribed degree of freedom (grip) keeps its velocity: its acceleration is masked.
    const double free_x = (fixed[p] & kFixX) ? 0.0 : 1.0;
    const double free_y = (fixed[p] & kFixY) ? 0.0 : 1.0;
    const double free_r = (fixed[p] & kFixRotation) ? 0.0 : 1.0;
    const double gx = damped(fx[p], vx[p]) * free_x;
    const double gy = damped(fy[p], vy[p]) * free_y;
    const double gt = damped(tq[p], om[p]) * free_r;
    const double im = constant_of(C.inv_mass, p);
    const double vx_new = vx[p] + gx * im * dt;
    const double vy_new = vy[p] + gy * im * dt;
    const double om_new = om[p] + gt * constant_of(C.inv_inertia, p) * dt;
    // Work of the damping forces over the step, with the step's mean velocity.
    dwork[p] -=
        ((gx - fx[p] * free_x) * (vx[p] + vx_new) + (gy - fy[p] * free_y) * (vy[p] + vy_new) +
         (gt - tq[p] * free_r) * (om[p] + om_new)) *
        0.5 * dt;
    vx[p] = vx_new;
    vy[p] = vy_new;
    om[p] = om_new;
    x[p] += vx_new * dt;
    y[p] += vy_new * dt;
    th[p] += om_new * dt;
    const double ddx = x[p] - xr[p], ddy = y[p] - yr[p];
    max_disp2 = std::max(max_disp2, ddx * ddx + ddy * ddy);
    const double r = constant_of(C.radius, p);
    const double ratio2 = (vx_new * vx_new + vy_new * vy_new) * (dt * dt) / (r * r);
    // NaN compares false: make it the largest ratio so the guard sees it.
    max_ratio2 =
        std::max(max_ratio2, ratio2 == ratio2 ? ratio2 : std::numeric_limits<double>::infinity());
  }
  return {max_disp2, max_ratio2};
}

// Runs loop(constants) with the disks' masses and radii held in registers when all disks
// share them, else read per disk.
template <class Loop>
MotionMaxima with_disk_constants(const MotionKernel& K, Loop loop) {
  if ((K.inv_mass.mask | K.inv_inertia.mask | K.radius.mask) == 0)
    return loop(DiskConstants<double>{K.inv_mass.data[0], K.inv_inertia.data[0], K.radius.data[0]});
  return loop(DiskConstants<const double*>{K.inv_mass.data, K.inv_inertia.data, K.radius.data});
}

// The portable path's motion kernel (the AVX2 and AVX-512 paths run motion_loop_blocks.hpp,
// which runs this loop for the disks after its last block).
inline MotionMaxima portable_motion_kernel(const MotionKernel& K, std::size_t begin,
                                           std::size_t end) {
  if (begin >= end) return {};
  return with_disk_constants(K,
                             [&](auto constants) { return motion_loop(K, constants, begin, end); });
}

}  // namespace
}  // namespace demdfn
