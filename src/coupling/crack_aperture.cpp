// Crack aperture (opening and slip of joint pairs) per inserted fracture.
#include "coupling/crack_aperture.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "solver/model.hpp"

namespace demdfn {

ApertureReport measure_apertures(const Model& model, const CouplingReport& coupling) {
  const ParticleStore& ps = model.particles;
  const auto& jp = coupling.joint_pairs;
  ApertureReport rep;
  rep.opening.assign(jp.size(), 0.0);
  rep.slip.assign(jp.size(), 0.0);
  for (const JointPair& p : jp)
    if (p.i < 0 || p.j < 0 || static_cast<std::size_t>(std::max(p.i, p.j)) >= ps.size())
      throw Error(
          fmt::format("crack aperture: joint pair ({}, {}) refers to a disk the model does "
                      "not have ({} disks); was the report made for another model?",
                      p.i, p.j, ps.size()));
  const auto n = static_cast<std::int64_t>(jp.size());
#pragma omp parallel for schedule(static) if (n > 8192)
  for (std::int64_t k = 0; k < n; ++k) {
    const JointPair& p = jp[k];
    const Vec2 b{ps.x[p.j] - ps.x[p.i], ps.y[p.j] - ps.y[p.i]};
    const Vec2 t{p.normal.y, -p.normal.x};
    const double sigma = p.normal_distance0 < 0.0 ? -1.0 : 1.0;
    rep.opening[k] = sigma * dot(b, p.normal) - std::abs(p.normal_distance0);
    rep.slip[k] = sigma * (dot(b, t) - p.tangential_distance0);
  }
  rep.fractures.resize(coupling.fractures.size());
  double sum_all = 0.0;
  for (std::size_t f = 0; f < coupling.fractures.size(); ++f) {
    const FractureCoupling& fc = coupling.fractures[f];
    FractureAperture& fa = rep.fractures[f];
    fa.id = fc.id;
    fa.pairs = fc.pair_count;
    if (fc.pair_count == 0) continue;
    double so = 0.0, ss = 0.0;
    fa.max_opening = -1e300;
    fa.min_opening = 1e300;
    for (std::size_t k = fc.first_pair; k < fc.first_pair + fc.pair_count; ++k) {
      so += rep.opening[k];
      ss += rep.slip[k];
      fa.max_opening = std::max(fa.max_opening, rep.opening[k]);
      fa.min_opening = std::min(fa.min_opening, rep.opening[k]);
      fa.max_abs_slip = std::max(fa.max_abs_slip, std::abs(rep.slip[k]));
    }
    fa.mean_opening = so / static_cast<double>(fc.pair_count);
    fa.mean_slip = ss / static_cast<double>(fc.pair_count);
  }
  for (std::size_t k = 0; k < jp.size(); ++k) {
    sum_all += rep.opening[k];
    rep.max_opening = k == 0 ? rep.opening[k] : std::max(rep.max_opening, rep.opening[k]);
  }
  if (!jp.empty()) rep.mean_opening = sum_all / static_cast<double>(jp.size());
  return rep;
}

}  // namespace demdfn
