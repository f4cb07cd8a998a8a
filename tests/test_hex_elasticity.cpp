// Hexagonal lattice in uniaxial stress: E and nu against the closed form (SPEC §9):
// E = 2 sqrt(3) kn (kn + ks) / (3 kn + ks) / t, nu = (kn - ks) / (3 kn + ks).
#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "model_fixtures.hpp"

namespace demdfn {
namespace {

struct Interior {
  double sxx = 0, syy = 0, exx = 0, eyy = 0;
};

// Love-formula average stress and least-squares strain over the disks of a central box.
Interior measure_interior(const Model& m, const std::vector<double>& x0,
                          const std::vector<double>& y0, double x_lo, double x_hi, double y_lo,
                          double y_hi) {
  const auto& P = m.particles;
  const auto& B = m.bonds;
  auto in = [&](std::size_t p) {
    return x0[p] > x_lo && x0[p] < x_hi && y0[p] > y_lo && y0[p] < y_hi;
  };
  Interior s;
  std::size_t members = 0;
  for (std::size_t p = 0; p < P.size(); ++p) members += in(p);
  double sum_xx = 0, sum_yy = 0;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double w = 0.5 * (in(B.i[k]) + in(B.j[k]));  // half of each bond per member end
    if (w == 0.0) continue;
    const double lx = P.x[B.j[k]] - P.x[B.i[k]], ly = P.y[B.j[k]] - P.y[B.i[k]];
    // Tension positive: sigma = sum f_i (x) l / A with f_i the bond force on i, l = x_j - x_i.
    sum_xx += w * B.force[k].fx * lx;
    sum_yy += w * B.force[k].fy * ly;
  }
  const double r = P.radius[0];
  const double area = static_cast<double>(members) * 2.0 * std::sqrt(3.0) * r * r * m.thickness;
  s.sxx = sum_xx / area;
  s.syy = sum_yy / area;
  // Strain: slopes of u_x(x) and u_y(y) by least squares.
  auto slope = [&](std::span<const double> pos0, std::span<const double> pos) {
    double sx = 0, su = 0, sxx = 0, sxu = 0, n = 0;
    for (std::size_t p = 0; p < P.size(); ++p) {
      if (!in(p)) continue;
      const double u = pos[p] - pos0[p];
      sx += pos0[p];
      su += u;
      sxx += pos0[p] * pos0[p];
      sxu += pos0[p] * u;
      n += 1;
    }
    return (n * sxu - sx * su) / (n * sxx - sx * sx);
  };
  s.exx = slope(x0, P.x);
  s.eyy = slope(y0, P.y);
  return s;
}

void check_lattice_constants(double stiffness_ratio, double sign) {
  const double r = 0.5e-3, width = 0.03, height = 0.03;
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, width, height, r);
  c.material.bond.stiffness.stiffness_ratio = stiffness_ratio;
  c.material.bond.tensile_strength = c.material.bond.cohesion = 1e15;
  c.solver.damping = 0.7;
  Model m = build_model(c);
  const std::vector<double> x0(m.particles.x.begin(), m.particles.x.end());
  const std::vector<double> y0(m.particles.y.begin(), m.particles.y.end());
  // Uniaxial stress: equal and opposite forces on the bottom and top rows.
  double y_min = 1e9, y_max = -1e9;
  for (double y : y0) y_min = std::min(y_min, y), y_max = std::max(y_max, y);
  const double force_per_disk = sign * 2.0;  // N
  std::vector<double> load(m.particles.size(), 0.0);
  for (std::size_t p = 0; p < m.particles.size(); ++p) {
    if (y0[p] < y_min + 0.1 * r) load[p] = -force_per_disk;
    if (y0[p] > y_max - 0.1 * r) load[p] = force_per_disk;
  }
  for (int s = 0; s < 20000; ++s) {
    m.compute_forces();
    for (std::size_t p = 0; p < m.particles.size(); ++p) m.particles.fy[p] += load[p];
    m.advance();
  }
  m.compute_forces();
  const Interior s =
      measure_interior(m, x0, y0, 0.3 * width, 0.7 * width, 0.3 * height, 0.7 * height);
  // Plane isotropic elasticity: eyy = (syy - nu sxx)/E, exx = (sxx - nu syy)/E.
  const double nu = (s.sxx * s.eyy - s.syy * s.exx) / (s.syy * s.eyy - s.sxx * s.exx);
  const double e = (s.syy - nu * s.sxx) / s.eyy;
  const double kn = m.bonds.kn[0], ks = m.bonds.ks[0];
  const double e_exact = 2.0 * std::sqrt(3.0) * kn * (kn + ks) / (3.0 * kn + ks) / m.thickness;
  const double nu_exact = (kn - ks) / (3.0 * kn + ks);
  EXPECT_NEAR(e / e_exact, 1.0, 0.01) << "E " << e << " vs " << e_exact;
  EXPECT_NEAR(nu, nu_exact, 0.01 * std::max(nu_exact, 0.1)) << "nu " << nu << " vs " << nu_exact;
  EXPECT_LT(std::abs(s.sxx), 0.05 * std::abs(s.syy));  // the interior is in uniaxial stress
}

TEST(HexLattice, ElasticConstantsInTensionMatchClosedForm) {
  check_lattice_constants(2.5, 1.0);
}
TEST(HexLattice, ElasticConstantsInCompressionMatchClosedForm) {
  check_lattice_constants(2.5, -1.0);
}
TEST(HexLattice, ElasticConstantsWithEqualStiffnessesMatchClosedForm) {
  check_lattice_constants(1.0, 1.0);  // nu = 0 when kn = ks
}

}  // namespace
}  // namespace demdfn
