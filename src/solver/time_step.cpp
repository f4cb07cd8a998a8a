#include "solver/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace demdfn {

namespace {

struct Stiffness {
  std::vector<double> translation, rotation;
};

Stiffness stiffness_sums(const Model& m) {
  const auto& P = m.particles;
  const std::size_t n = P.size();
  Stiffness s{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  const auto& B = m.bonds;
  for (std::size_t k = 0; k < B.size(); ++k) {
    if (B.state[k] != BondState::intact) continue;
    for (std::int32_t p : {B.i[k], B.j[k]}) {
      const double arm = P.radius[p];
      s.translation[p] += B.kn[k] + B.ks[k];
      s.rotation[p] += B.ks[k] * arm * arm + B.kb[k];
    }
  }
  const auto& C = m.contacts;
  for (std::size_t k = 0; k < C.size(); ++k)
    for (std::int32_t p : {C.i[k], C.j[k]}) {
      s.translation[p] += C.kn[k] + C.ks[k];
      s.rotation[p] += C.ks[k] * P.radius[p] * P.radius[p];
    }
  const auto& W = m.wall_contacts;
  for (std::size_t k = 0; k < W.size(); ++k) {
    const std::int32_t p = W.particle[k];
    s.translation[p] += W.kn[k] + W.ks[k];
    s.rotation[p] += W.ks[k] * P.radius[p] * P.radius[p];
  }
  for (std::size_t p = 0; p < n; ++p)
    if (s.translation[p] <= 0.0) {
      const double kn = m.contact_stiffness.kn(P.radius[p], P.radius[p], m.thickness);
      const double ks = m.contact_stiffness.ks_from(kn);
      s.translation[p] = 2.0 * (kn + ks);
      s.rotation[p] = 2.0 * ks * P.radius[p] * P.radius[p];
    }
  return s;
}

}  // namespace

CriticalStep critical_time_step(const Model& m) {
  const auto& P = m.particles;
  const Stiffness s = stiffness_sums(m);
  CriticalStep best;
  best.time_step = 0.0;
  bool first = true;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const double t_tr = std::sqrt(P.mass[p] / s.translation[p]);
    const double t_rot = s.rotation[p] > 0.0 ? std::sqrt(P.inertia[p] / s.rotation[p]) : t_tr;
    const double t = std::min(t_tr, t_rot);
    if (first || t < best.time_step) {
      best = {t, p, t_rot < t_tr};
      first = false;
    }
  }
  return best;
}

double apply_density_scaling(Model& m, double target, double safety) {
  auto& P = m.particles;
  const Stiffness s = stiffness_sums(m);
  double largest = 1.0;
  const double t_crit = target / safety;
  for (std::size_t p = 0; p < P.size(); ++p) {
    // Mass (and inertia, with the same factor) needed for sqrt(m/k) = t_crit.
    const double t_tr = std::sqrt(P.mass[p] / s.translation[p]);
    const double t_rot = s.rotation[p] > 0.0 ? std::sqrt(P.inertia[p] / s.rotation[p]) : t_tr;
    const double t = std::min(t_tr, t_rot);
    const double factor = (t_crit / t) * (t_crit / t);
    if (factor <= 1.0) continue;
    largest = std::max(largest, factor);
    P.mass[p] *= factor;
    P.inertia[p] *= factor;
    P.inv_mass[p] = 1.0 / P.mass[p];
    P.inv_inertia[p] = 1.0 / P.inertia[p];
  }
  return largest;
}

}  // namespace demdfn
