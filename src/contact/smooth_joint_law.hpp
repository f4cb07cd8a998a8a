// Smooth-joint contact law (after Mas Ivars et al. 2011, as PFC's unbonded smooth joint), for
// the contacts of joint pairs: the forces act in the frame of the fracture plane (unit normal
// n from disk i to disk j, shear direction t = perp(n)), not along the centre line, so that
// the disks slide along the plane instead of rolling over each other.
//
//   closure  u_n = u_touch - (x_j - x_i) . n + dilation   (> 0: the faces are pressed together)
//   normal   F_n = kn u_n (compression only: an open joint carries nothing, its history is lost)
//   shear    F_s = F_s + ks du_s, du_s = (v_j - v_i) . t dt (translations only: rotating disks
//            do not slide along a flat plane), limited to |F_s| <= mu F_n
//   slip     when limited, the slip distance (|F_s trial| - mu F_n) / ks opens the joint by
//            slip tan(psi): the dilation grows by that much and F_n by kn slip tan(psi).
//
// Unbonded joint: no tension and no cohesion. The force acts through the disk centres (on i
// -F_n n + F_s t, on j the opposite, no torque): the law sees only the centres' motion, so a
// force off the centres would do work on rotations that no strain energy accounts for.
#pragma once
#include <cmath>

namespace demdfn {

struct SmoothJointResult {
  double fn;         // compression positive, along n
  double fs;         // shear force on the first body along t
  double dilation;   // accumulated normal opening from slip, m (history)
  double slip_work;  // friction work of this step, J
};

inline SmoothJointResult smooth_joint(double closure, double kn, double ks, double mu,
                                      double tan_dilation, double fs_old, double dilation_old,
                                      double shear_increment) {
  const double u = closure + dilation_old;
  if (u <= 0.0) return {0.0, 0.0, 0.0, 0.0};
  double fn = kn * u;
  double fs = fs_old + ks * shear_increment;
  const double limit = mu * fn;
  double dilation = dilation_old;
  double work = 0.0;
  if (std::abs(fs) > limit) {
    const double slip = (std::abs(fs) - limit) / ks;  // slip distance this step
    fs = std::copysign(limit, fs);
    work = limit * slip;
    const double opening = slip * tan_dilation;
    dilation += opening;
    fn += kn * opening;
  }
  return {fn, fs, dilation, work};
}

}  // namespace demdfn
