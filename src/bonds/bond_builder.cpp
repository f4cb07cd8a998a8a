#include "bonds/bond_builder.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/cell_grid.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"

namespace demdfn {

BondStiffness bond_stiffness(const StiffnessInput& input, double ri, double rj) {
  if (input.modulus) {
    // Deformability method: kn = E_c A / L with L = r_i + r_j, i.e. kn_bar = E_c / L.
    const double kn_bar = *input.modulus / (ri + rj);
    return {kn_bar, kn_bar / input.stiffness_ratio.value_or(*StiffnessInput{}.stiffness_ratio)};
  }
  if (input.normal && input.shear) return {*input.normal, *input.shear};
  // Neither form given: the documented defaults.
  return bond_stiffness(StiffnessInput{}, ri, rj);
}

namespace {

// Strength of one bond around `mean` with the configured scatter (mean preserved).
double scattered(const BondParams& c, double mean, Rng& rng) {
  switch (c.strength_scatter) {
    case BondParams::Scatter::none:
      return mean;
    case BondParams::Scatter::weibull:
      return rng.weibull(c.weibull_modulus, mean / std::tgamma(1.0 + 1.0 / c.weibull_modulus));
    case BondParams::Scatter::normal:
      for (int tries = 0; tries < 1000; ++tries) {
        const double v = rng.normal(mean, c.coefficient_of_variation * mean);
        if (v > 0.0) return v;
      }
      return mean;
  }
  return mean;
}

}  // namespace

BondStore create_bonds(const ParticleStore& P, const BondParams& config, double gap_tolerance,
                       double thickness) {
  BondStore B;
  B.tan_friction = std::tan(config.friction_angle_deg * std::numbers::pi / 180.0);
  const std::size_t n = P.size();
  if (config.enabled && n > 1) {
    double rmax = 0.0;
    for (double r : P.radius) rmax = std::max(rmax, r);
    CellGrid grid;
    grid.build(P.x, P.y, 2.0 * rmax + gap_tolerance);
    Rng rng(config.scatter_seed);
    const double t = thickness;
    grid.for_each_pair(
        P.x, P.y,
        [&](std::size_t a, std::size_t b) { return P.radius[a] + P.radius[b] + gap_tolerance; },
        [&](std::size_t a, std::size_t b) {
          const double ra = P.radius[a], rb = P.radius[b];
          const double d = std::hypot(P.x[b] - P.x[a], P.y[b] - P.y[a]);
          const double rbar = config.radius_multiplier * std::min(ra, rb);
          const double area = 2.0 * rbar * t;
          const double inertia = 2.0 * rbar * rbar * rbar * t / 3.0;  // (2 rbar)^3 t / 12
          const BondStiffness k = bond_stiffness(config.stiffness, ra, rb);
          const double sigma_c = scattered(config, config.tensile_strength, rng);
          const double cohesion = scattered(config, config.cohesion, rng);
          B.add(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), d, k.kn_bar * area,
                k.ks_bar * area, k.kn_bar * inertia, area, rbar, inertia, sigma_c, cohesion);
        });
  }
  B.build_incidence(n);
  return B;
}

}  // namespace demdfn
