// Linear unbonded contact: normal spring on overlap (compression only), incremental shear
// spring limited by Coulomb friction. Slip work is accumulated for the energy ledger.
#pragma once
#include <cmath>

namespace demdfn {

struct LinearContactResult {
  double fn;  // compression positive
  double fs;  // shear force along t on the first body
  double slip_work;
};

inline LinearContactResult linear_contact(double overlap, double kn, double ks, double mu,
                                          double fs_old, double shear_increment) {
  if (overlap <= 0.0) return {0.0, 0.0, 0.0};
  const double fn = kn * overlap;
  double fs = fs_old + ks * shear_increment;
  const double limit = mu * fn;
  double slip = 0.0;
  if (std::abs(fs) > limit) {
    const double limited = std::copysign(limit, fs);
    slip = std::abs(fs - limited) * limit / ks;  // force times slip distance
    fs = limited;
  }
  return {fn, fs, slip};
}

}  // namespace demdfn
