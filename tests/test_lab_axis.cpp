// Lab-test measurement: the gauge-region stress does not depend on where the rows of a lattice
// fall against the gauge region's edges (square and hexagonal lattices over a range of widths,
// loaded along y, x and at 30 degrees, against the closed forms of an affine strain), the
// loading axis (platens, grips, a compression test along x against the hexagonal lattice's
// closed form), and the radical Voronoi cells the gauge area is made of.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "core/error.hpp"
#include "job/run_job.hpp"
#include "lab/lab_test.hpp"
#include "model_fixtures.hpp"

namespace demdfn {
namespace {

constexpr double kR = 0.5e-3;
constexpr double kTolerance = 2e-4;

// sigma_aa / eps_aa of the gauge region under the affine strain eps a (x) a (uniaxial strain
// along the loading axis a), bond forces from the displaced positions alone (no shear
// increments: the normal springs carry the load). The branch vectors are the deformed ones
// and the cells the undeformed ones, so the ratio is exact to first order in eps (1e-4):
// kTolerance below.
double affine_modulus(PackingParams::Kind packing, double width, double axis_deg) {
  Config c = testing::lattice_config(packing, width, 2.0 * width, kR);
  c.test.kind = TestParams::Kind::compression;
  c.test.equilibration_steps = 10;  // platens at rest
  c.test.record_interval = 1;
  c.test.loading_axis_deg = axis_deg;
  Model m = build_model(c);
  LabTest lab(c.test, {}, c.sample.thickness);
  lab.set_up(m);
  const Vec2 a = loading_axis_vector(axis_deg);
  const double eps = -1e-4;  // shortening along a (compression: positive strain and stress)
  auto& P = m.particles;
  const Vec2 centre{0.5 * width, width};
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Vec2 d{P.x[p] - centre.x, P.y[p] - centre.y};
    const double s = dot(d, a);
    P.x[p] += eps * s * a.x;
    P.y[p] += eps * s * a.y;
  }
  m.request_rebuild();
  m.compute_forces();
  lab.after_step(m, {});
  const CurveRow& row = lab.curve().back();
  return row.gauge_axial_stress / -eps;
}

TEST(GaugeStress, SquareLatticeGivesKnOverTWhateverTheWidth) {
  // Square lattice, uniaxial strain along a lattice direction: only the links along it stretch,
  // sigma = kn eps 2R / (2R t): E = kn / t. The earlier branch-fraction weighting read
  // -5.3, +4.7, -4.4 % at W = 19, 21, 23 mm.
  const double kn = 20e9;  // per link, E_c t for equal radii (t = 1 m)
  for (double width = 0.019; width <= 0.0231; width += 0.0005)
    for (double axis : {90.0, 0.0})
      EXPECT_NEAR(affine_modulus(PackingParams::Kind::square, width, axis) / kn, 1.0, kTolerance)
          << "W = " << width << ", axis " << axis;
}

TEST(GaugeStress, HexagonalLatticeGivesItsClosedFormWhateverTheWidthAndAxis) {
  // Hexagonal lattice, links at 0, 60, 120 degrees: a uniaxial strain eps along a stretches a
  // link at angle phi by 2R eps cos^2(phi - theta); sigma_aa = (1 / (2 sqrt 3 R^2 t)) sum over
  // the three directions of kn (2R)^2 eps cos^4(phi - theta) = 9 kn eps / (4 sqrt 3 t), the
  // same along every axis (the lattice is isotropic).
  const double kn = 20e9, expected = 9.0 * kn / (4.0 * std::sqrt(3.0));
  for (double width = 0.019; width <= 0.0231; width += 0.0005)
    for (double axis : {90.0, 0.0, 30.0})
      EXPECT_NEAR(affine_modulus(PackingParams::Kind::hexagonal, width, axis) / expected, 1.0,
                  kTolerance)
          << "W = " << width << ", axis " << axis;
}

TEST(GaugeStress, RadicalCellsOfLatticesAndOfUnequalDisks) {
  // Hexagonal lattice of spacing 2R: the cell is the regular hexagon 2 sqrt(3) R^2.
  std::vector<Vec2> c{{0, 0}};
  std::vector<double> r{kR};
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    c.push_back({2 * kR * std::cos(a), 2 * kR * std::sin(a)});
    r.push_back(kR);
  }
  std::vector<std::uint32_t> all{1, 2, 3, 4, 5, 6};
  const RadicalCell hex = radical_cell(c, r, 0, all, 6 * kR);
  EXPECT_NEAR(hex.area / (2 * std::sqrt(3.0) * kR * kR), 1.0, 1e-12);
  EXPECT_NEAR(hex.farthest, 2.0 * kR / std::sqrt(3.0), 1e-15);
  // A disk of radius 1 between four of radius 2 at distance 4: the radical lines lie at
  // (16 + 1 - 4) / 8 = 1.625 from it, so the cell is a square of side 3.25.
  const std::vector<Vec2> five{{0, 0}, {4, 0}, {0, 4}, {-4, 0}, {0, -4}};
  const std::vector<double> radii{1.0, 2.0, 2.0, 2.0, 2.0};
  EXPECT_NEAR(radical_cell(five, radii, 0, {1, 2, 3, 4}, 5.0).area, 3.25 * 3.25, 1e-12);
  // Without the neighbour below, the cell is open: it reaches the clipping square.
  EXPECT_NEAR(radical_cell(five, radii, 0, {1, 2, 3}, 5.0).farthest, std::hypot(1.625, 5.0), 1e-12);
}

TEST(LoadingAxis, PlatensAndGripsAcrossTheAxis) {
  for (double axis : {90.0, 0.0, 45.0}) {
    Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.02, 0.02, kR);
    c.sample.shape = SampleParams::Shape::disc;
    c.sample.diameter = 0.02;
    c.test.kind = TestParams::Kind::brazilian;
    c.test.loading_axis_deg = axis;
    Model m = build_model(c);
    LabTest lab(c.test, {}, 1.0);
    lab.set_up(m);
    const Vec2 a = loading_axis_vector(axis);
    ASSERT_EQ(m.walls.size(), 2u);
    for (const Wall& w : m.walls) {
      // Each platen runs across the axis...
      EXPECT_NEAR(dot(w.p2 - w.p1, a), 0.0, 1e-15) << axis;
      // ...and touches the disc's edge: no disk centre beyond it less than a radius away.
      double closest = 1e9;
      for (std::size_t p = 0; p < m.particles.size(); ++p) {
        const Vec2 q{m.particles.x[p], m.particles.y[p]};
        closest = std::min(closest, std::abs(dot(q - w.p1, a)));
      }
      EXPECT_NEAR(closest, kR, 1e-12) << axis;
    }
    // Along the axis the platens move together.
    EXPECT_GT(dot(m.walls[0].velocity, a), -1e-30);
    EXPECT_LT(dot(m.walls[1].velocity, a), 1e-30);
  }
  // Tension along x: grip bands at the left and right ends, held along x only.
  Config t = testing::lattice_config(PackingParams::Kind::hexagonal, 0.04, 0.02, kR);
  t.test.kind = TestParams::Kind::tension;
  t.test.loading_axis_deg = 0.0;
  Model m = build_model(t);
  LabTest lab(t.test, {}, 1.0);
  lab.set_up(m);
  ASSERT_EQ(m.grips.size(), 2u);
  std::size_t held = 0;
  for (std::size_t p = 0; p < m.particles.size(); ++p)
    if (m.particles.fixed[p]) {
      ++held;
      EXPECT_EQ(m.particles.fixed[p], kFixX);
      EXPECT_TRUE(m.particles.x[p] < 0.003 || m.particles.x[p] > 0.037) << m.particles.x[p];
    }
  EXPECT_GT(held, 20u);
  // Lateral-free grips cannot hold an oblique axis.
  t.test.loading_axis_deg = 30.0;
  Model oblique = build_model(t);
  LabTest bad(t.test, {}, 1.0);
  EXPECT_THROW(bad.set_up(oblique), Error);
}

TEST(LoadingAxis, CompressionAlongXGivesTheHexagonalLatticeConstants) {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.04, 0.02, kR);
  c.solver.damping = 0.7;
  c.solver.steps = 200000;
  c.test.kind = TestParams::Kind::compression;
  c.test.loading_axis_deg = 0.0;
  c.test.max_strain = 6e-4;
  RunJobOptions o;
  o.out = testing::test_dir("lab_axis_x");
  o.progress = false;
  run_job(c, o);
  const auto s = nlohmann::json::parse(testing::read_file(o.out / "summary.json"));
  const double kn = 20e9, ks = kn / 2.5;
  const double e = 2.0 * std::sqrt(3.0) * kn * (kn + ks) / (3.0 * kn + ks);
  EXPECT_NEAR(s["youngs_modulus_pa"].get<double>() / e, 1.0, 0.02);
  EXPECT_NEAR(s["poisson_ratio"].get<double>() / ((kn - ks) / (3.0 * kn + ks)), 1.0, 0.02);
}

}  // namespace
}  // namespace demdfn
