// The smooth-joint law of joint pairs against closed forms (two disks across an inclined joint,
// pushed and sheared), the plane recorded by the coupling, a block sliding down an inclined
// fracture, bit-identical resumption and thread-count independence with smooth joints, the
// [material.joint] keys, and the crack-aperture time series of a run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.hpp"
#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/placements.hpp"
#include "job/run_job.hpp"
#include "model_fixtures.hpp"

namespace demdfn {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::read_file;
using testing::test_dir;

constexpr double kPi = std::numbers::pi;
constexpr double kR = 1e-3;  // disk radius, m
constexpr double kKn = 1e8;  // contact stiffness, N/m
constexpr double kKs = 4e7;
constexpr double kMu = 0.5;

// Disks 0 at the origin and 1 at (2r, 0), touching, unbonded, a joint pair whose joint plane
// has the unit normal n = (cos a, sin a) from disk 0 to disk 1 (so the plane is inclined at a
// to the centre line's normal), faces touching at the insertion geometry.
Model two_disks_across_joint(double a, JointLaw::Kind law) {
  Model m;
  m.particles.add(0.0, 0.0, kR, 2650.0, 1.0);
  m.particles.add(2.0 * kR, 0.0, kR, 2650.0, 1.0);
  m.bonds.build_incidence(2);
  m.damping = 0.0;
  m.skin = 0.1 * kR;
  m.time_step = 1e-7;
  m.contact_stiffness.by_modulus = false;
  m.contact_stiffness.normal = kKn;
  m.contact_stiffness.shear = kKs;
  m.joint_friction = kMu;
  m.joint_law.kind = law;
  m.joints.assign({Model::pair_key(0, 1)},
                  {JointPlane{std::cos(a), std::sin(a), 2.0 * kR * std::cos(a)}});
  return m;
}

Vec2 force_on(const Model& m, int p) {
  return {m.particles.fx[p], m.particles.fy[p]};
}

// Moves disk 1 by `shift` and gives it velocity `v`, then computes the forces once.
Vec2 push(Model& m, Vec2 shift, Vec2 v = {}) {
  m.particles.x[1] += shift.x;
  m.particles.y[1] += shift.y;
  m.particles.vx[1] = v.x;
  m.particles.vy[1] = v.y;
  m.request_rebuild();
  m.compute_forces();
  EXPECT_EQ(m.contacts.size(), 1u);
  return force_on(m, 0);
}

TEST(SmoothJoint, NormalForceIsAlongTheJointNormalWithMagnitudeKnUn) {
  const double delta = 1e-6;  // closure along the joint normal, m
  for (double deg : {0.0, 20.0, 35.0, 50.0}) {
    const double a = deg * kPi / 180.0;
    const Vec2 n{std::cos(a), std::sin(a)};
    Model smooth = two_disks_across_joint(a, JointLaw::Kind::smooth);
    const Vec2 f = push(smooth, -delta * n);
    // On disk 0: -kn delta n (compression pushes it away from disk 1 along the joint normal).
    EXPECT_NEAR(f.x, -kKn * delta * n.x, 1e-9 * kKn * delta) << deg;
    EXPECT_NEAR(f.y, -kKn * delta * n.y, 1e-9 * kKn * delta) << deg;
    EXPECT_NEAR(smooth.contacts.fn[0], kKn * delta, 1e-9 * kKn * delta);
    // Equal and opposite on disk 1.
    EXPECT_EQ(force_on(smooth, 1).x, -f.x);
    EXPECT_EQ(force_on(smooth, 1).y, -f.y);

    // The frictional law, same geometry: along the centre line, magnitude kn (2r - d).
    Model frictional = two_disks_across_joint(a, JointLaw::Kind::frictional);
    const Vec2 g = push(frictional, -delta * n);
    const Vec2 b{2.0 * kR - delta * n.x, -delta * n.y};
    const double d = norm(b);
    const double fn = kKn * (2.0 * kR - d);
    EXPECT_NEAR(g.x, -fn * b.x / d, 1e-6 * fn) << deg;
    EXPECT_NEAR(g.y, -fn * b.y / d, 1e-6 * fn) << deg;
    // The two directions differ by the joint's inclination (within the small rotation of the
    // centre line by the push).
    const double angle = std::acos(dot(f, g) / (norm(f) * norm(g)));
    EXPECT_NEAR(angle, a, 1e-3) << deg;
  }
}

TEST(SmoothJoint, ShearForceIsAlongTheJointPlaneKsUsThenCappedAtMuFn) {
  const double delta = 1e-6;
  for (double deg : {0.0, 30.0, 45.0}) {
    const double a = deg * kPi / 180.0;
    const Vec2 n{std::cos(a), std::sin(a)}, t{-std::sin(a), std::cos(a)};
    // Elastic: disk 1 moves along the plane by us = v dt in the step.
    const double v = 1e-3;  // m/s -> us = 1e-10 m, ks us = 4e-3 N < mu kn delta = 50 N
    Model m = two_disks_across_joint(a, JointLaw::Kind::smooth);
    const Vec2 f = push(m, -delta * n, v * t);
    const double us = v * m.time_step;
    EXPECT_NEAR(dot(f, t), kKs * us, 1e-9 * kKs * us) << deg;
    EXPECT_NEAR(dot(f, n), -kKn * delta, 1e-9 * kKn * delta) << deg;
    EXPECT_NEAR(m.contacts.fs[0], kKs * us, 1e-9 * kKs * us);
    // The force acts through the centres: no torque.
    EXPECT_EQ(m.particles.torque[0], 0.0);
    EXPECT_EQ(m.particles.torque[1], 0.0);

    // Sliding: the trial shear force exceeds the Coulomb cap, |Fs| = mu kn delta.
    Model s = two_disks_across_joint(a, JointLaw::Kind::smooth);
    const Vec2 g = push(s, -delta * n, -1e4 * t);
    EXPECT_NEAR(dot(g, t), -kMu * kKn * delta, 1e-9 * kKn * delta) << deg;
    EXPECT_NEAR(dot(g, n), -kKn * delta, 1e-9 * kKn * delta) << deg;
    EXPECT_GT(s.contacts.slip_work[0], 0.0);
    EXPECT_EQ(s.contacts.dilation[0], 0.0);  // dilation angle 0 by default
  }
}

TEST(SmoothJoint, DilationRaisesTheNormalForceByKnTimesSlipTanPsi) {
  const double delta = 1e-6, a = 0.3;
  const Vec2 n{std::cos(a), std::sin(a)}, t{-std::sin(a), std::cos(a)};
  Model m = two_disks_across_joint(a, JointLaw::Kind::smooth);
  m.joint_law.tan_dilation = std::tan(10.0 * kPi / 180.0);
  const double v = 100.0;  // us = v dt = 1e-5 m: ks us = 400 N > mu kn delta = 50 N, it slips
  const Vec2 f = push(m, -delta * n, v * t);
  const double us = v * m.time_step;
  const double slip = (kKs * us - kMu * kKn * delta) / kKs;
  ASSERT_GT(slip, 0.0);
  EXPECT_NEAR(m.contacts.dilation[0], slip * m.joint_law.tan_dilation, 1e-9 * slip);
  EXPECT_NEAR(-dot(f, n), kKn * (delta + slip * m.joint_law.tan_dilation), 1e-9 * kKn * delta);
  EXPECT_NEAR(dot(f, t), kMu * kKn * delta, 1e-9 * kKn * delta);
}

// Disk 1 hits disk 0 along the centre line; the joint plane is inclined at 30 deg, so the
// disks are deflected along it. Returns (kinetic + strain + friction work) / initial kinetic
// energy - 1 after they separated, and the friction work / initial kinetic energy.
std::pair<double, double> impact_energy_error(double mu) {
  Model m = two_disks_across_joint(30.0 * kPi / 180.0, JointLaw::Kind::smooth);
  m.joint_friction = mu;
  m.time_step = 2e-7;  // about 100 steps per contact
  m.particles.vx[1] = -0.1;
  const double e0 = m.energy().total_mechanical();
  double max_strain = 0.0;
  for (int s = 0; s < 600; ++s) {
    m.step();
    max_strain = std::max(max_strain, m.energy().contact_strain);
  }
  const EnergyLedger e = m.energy();
  EXPECT_GT(max_strain, 0.1 * e0) << "the disks must collide";
  EXPECT_EQ(e.contact_strain, 0.0) << "and separate";
  EXPECT_EQ(m.particles.omega[0], 0.0) << "no torque";
  EXPECT_EQ(m.particles.omega[1], 0.0);
  return {(e.total_mechanical() + e.friction_dissipated) / e0 - 1.0, e.friction_dissipated / e0};
}

TEST(SmoothJoint, ImpactAcrossAnInclinedJointConservesEnergyWithoutDamping) {
  // Frictionless: elastic, the leapfrog error only (8e-5 measured, second order in dt).
  const auto [elastic, no_work] = impact_energy_error(0.0);
  EXPECT_LT(std::abs(elastic), 5e-4);
  EXPECT_EQ(no_work, 0.0);
  // Sliding (mu = 0.5): 12 % of the energy goes to friction; the slip-work estimate of the
  // linear law (limit x slip distance per step) is first order in dt (4.4e-3 measured).
  const auto [sliding, work] = impact_energy_error(0.5);
  EXPECT_GT(work, 0.05);
  EXPECT_LT(std::abs(sliding), 1e-2);
}

TEST(SmoothJoint, OpenJointCarriesNoTension) {
  const double a = 0.4;
  const Vec2 n{std::cos(a), std::sin(a)}, t{-std::sin(a), std::cos(a)};
  // Closer along the centre line but opened along the joint normal: disk 1 moves along +n
  // then back along the plane so that the centre distance drops below 2r.
  Model m = two_disks_across_joint(a, JointLaw::Kind::smooth);
  const Vec2 f = push(m, 1e-7 * n + 2e-4 * t);
  ASSERT_LT(norm(Vec2{m.particles.x[1], m.particles.y[1]}), 2.0 * kR);
  EXPECT_EQ(f.x, 0.0);
  EXPECT_EQ(f.y, 0.0);
  EXPECT_EQ(m.contacts.fn[0], 0.0);
}

TEST(SmoothJoint, FrameTakenAtFirstContactSurvivesRebuilds) {
  // A joint pair without a recorded plane takes its centre line (here x) when the contact forms.
  Model m = two_disks_across_joint(0.0, JointLaw::Kind::smooth);
  m.joints.assign({Model::pair_key(0, 1)});  // no plane recorded
  m.rebuild_contacts();
  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts.joint_nx[0], 1.0);
  EXPECT_EQ(m.contacts.joint_ny[0], 0.0);
  // Disk 1 moves off the x axis and the list is rebuilt: the contact keeps its first frame.
  const double delta = 1e-6;
  const Vec2 f = push(m, {-delta, 2e-5});  // still touching: (2r - delta)^2 + 2e-5^2 < (2r)^2
  EXPECT_EQ(m.contacts.joint_nx[0], 1.0);
  EXPECT_EQ(m.contacts.joint_ny[0], 0.0);
  EXPECT_NEAR(f.x, -kKn * delta, 1e-9 * kKn * delta);
  EXPECT_EQ(f.y, 0.0);
}

TEST(SmoothJoint, CouplingRecordsTheFracturePlaneAndRebuildsKeepIt) {
  // Two bonded disks along x, a fracture through the middle of their link dipping at 30 deg.
  Model m = testing::two_bonded_disks(kR, 1e8, 4e7, 1e12, 1e12);
  m.contact_stiffness.by_modulus = false;
  m.contact_stiffness.normal = kKn;
  m.contact_stiffness.shear = kKs;
  m.joint_law.kind = JointLaw::Kind::smooth;
  const double dip = 30.0 * kPi / 180.0;
  const Vec2 c{kR, 0.0}, d{std::cos(dip), std::sin(dip)};
  couple_fractures(
      m, explicit_segments({{c.x - kR * d.x, c.y - kR * d.y, c.x + kR * d.x, c.y + kR * d.y}}));
  ASSERT_EQ(m.joints.size(), 1u);
  ASSERT_EQ(m.joints.planes().size(), 1u);
  // The fracture normal perp(d) = (-sin, cos), turned to point from disk 0 to disk 1.
  const JointPlane p = m.joints.plane(0);
  EXPECT_NEAR(p.nx, std::sin(dip), 1e-15);
  EXPECT_NEAR(p.ny, -std::cos(dip), 1e-15);
  EXPECT_NEAR(p.touch, 2.0 * kR * std::sin(dip), 1e-18);
  m.rebuild_contacts();
  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts.kind[0], ContactKind::joint);
  EXPECT_EQ(m.contacts.joint_nx[0], p.nx);
  EXPECT_EQ(m.contacts.joint_touch[0], p.touch);
  // Pushed along the fracture normal: the force follows it.
  const double delta = 1e-6;
  m.particles.x[1] -= delta * p.nx;
  m.particles.y[1] -= delta * p.ny;
  m.compute_forces();
  EXPECT_NEAR(m.particles.fx[0], -kKn * delta * p.nx, 1e-9 * kKn * delta);
  EXPECT_NEAR(m.particles.fy[0], -kKn * delta * p.ny, 1e-9 * kKn * delta);
  // A second insertion crossing the same link does not change the plane.
  couple_fractures(m, explicit_segments({{kR, -kR, kR, kR}}, 5));
  EXPECT_EQ(m.joints.plane(0).nx, p.nx);
}

TEST(SmoothJoint, ARegularContactMadeJointByAFractureTakesTheFracturePlane) {
  Model m = two_disks_across_joint(0.0, JointLaw::Kind::smooth);
  m.joints.clear();
  const double delta = 1e-6;
  m.particles.x[1] -= delta;  // pressed together: a regular contact with a force
  m.compute_forces();
  ASSERT_EQ(m.contacts.kind[0], ContactKind::regular);
  ASSERT_GT(m.contacts.fn[0], 0.0);
  // A fracture through the contact at 60 deg: the next rebuild gives the contact its plane.
  const double dip = 60.0 * kPi / 180.0;
  couple_fractures(m, explicit_segments({{kR - kR * std::cos(dip), -kR * std::sin(dip),
                                          kR + kR * std::cos(dip), kR * std::sin(dip)}}));
  m.compute_forces();
  ASSERT_EQ(m.contacts.kind[0], ContactKind::joint);
  EXPECT_NEAR(m.contacts.joint_nx[0], std::sin(dip), 1e-15);
  EXPECT_NEAR(m.contacts.joint_ny[0], -std::cos(dip), 1e-15);
  // Force-free at insertion exactly when the frictional law is: the overlap along the centre
  // line, delta, is kept as the closure along the joint normal.
  EXPECT_NEAR(m.contacts.fn[0], kKn * delta, 1e-6 * kKn * delta);
}

// A block on an inclined fracture, the lower block held fixed, under a gravity-like body force:
// returns the displacement of the upper block's centroid when it has slid about 0.2 r.
struct Slide {
  Vec2 displacement;
  std::size_t steps = 0;
};

Slide slide_down_the_fracture(JointLaw::Kind law, double dip_deg, double mu) {
  const double r = 0.5e-3, w = 0.012, h = 0.008;
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, w, h, r);
  c.material.bond.tensile_strength = c.material.bond.cohesion = 1e12;
  c.solver.damping = 0.3;
  Model m = build_model(c);
  m.joint_friction = mu;
  m.joint_law.kind = law;
  const double dip = dip_deg * kPi / 180.0;
  const Vec2 d{std::cos(dip), std::sin(dip)};
  const Vec2 o{0.5 * w, 0.5 * h + 0.123 * r};  // no disk centre on the fracture
  couple_fractures(
      m, explicit_segments({{o.x - w * d.x, o.y - w * d.y, o.x + w * d.x, o.y + w * d.y}}));
  auto& P = m.particles;
  std::vector<std::size_t> upper;
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (cross(d, Vec2{P.x[p], P.y[p]} - o) > 0.0) {
      upper.push_back(p);
    } else {
      P.fixed[p] = kFixAll;
    }
  }
  auto centroid = [&] {
    Vec2 s;
    for (std::size_t p : upper) s = s + Vec2{P.x[p], P.y[p]};
    return (1.0 / static_cast<double>(upper.size())) * s;
  };
  const Vec2 start = centroid();
  const double g = 3e4;  // m/s^2, gravity-like, large so that the test is short
  Slide out;
  for (; out.steps < 20000; ++out.steps) {
    m.compute_forces();
    for (std::size_t p : upper) P.fy[p] -= P.mass[p] * g;
    m.advance();
    if ((out.steps & 63u) == 0 && norm(centroid() - start) > 0.2 * r) break;
  }
  out.displacement = centroid() - start;
  return out;
}

TEST(SmoothJoint, BlockSlidesAlongAnInclinedFracture) {
  const double dip_deg = 25.0, mu = 0.1;  // tan 25 deg = 0.47 > mu: it slides
  const double dip = dip_deg * kPi / 180.0;
  const Vec2 downhill{-std::cos(dip), -std::sin(dip)};
  const Slide smooth = slide_down_the_fracture(JointLaw::Kind::smooth, dip_deg, mu);
  ASSERT_GT(norm(smooth.displacement), 0.19 * 0.5e-3) << "the block must slide";
  const double smooth_error = std::acos(
      std::clamp(dot(smooth.displacement, downhill) / norm(smooth.displacement), -1.0, 1.0));
  EXPECT_LT(smooth_error * 180.0 / kPi, 3.0) << "slides along the plane";
  // The frictional law on the same fracture: the disks ride over each other, so the block
  // moves off the plane's direction (or not at all).
  const Slide frictional = slide_down_the_fracture(JointLaw::Kind::frictional, dip_deg, mu);
  const double f_norm = norm(frictional.displacement);
  const double frictional_error =
      f_norm > 0.0
          ? std::acos(std::clamp(dot(frictional.displacement, downhill) / f_norm, -1.0, 1.0))
          : kPi;
  RecordProperty("smooth_error_deg", std::to_string(smooth_error * 180.0 / kPi));
  RecordProperty("frictional_error_deg", std::to_string(frictional_error * 180.0 / kPi));
  std::cout << "direction error: smooth " << smooth_error * 180.0 / kPi << " deg after "
            << smooth.steps << " steps; frictional " << frictional_error * 180.0 / kPi
            << " deg, |u| = " << f_norm << " m after " << frictional.steps << " steps\n";
  EXPECT_GT(frictional_error, 2.0 * smooth_error);
}

// ---------------------------------------------------------------------------------------
// Runs with smooth joints

// A config as a run folder holds it (resume reads it back from there): [[dfn]] texts resolved.
Config resolved(const Config& c) {
  return parse_config(to_toml(c), "resolved.toml");
}

Config smooth_compression_config() {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.01, 0.012, 0.5e-3);
  c.solver.damping = 0.7;
  c.solver.steps = 200000;
  c.test.kind = TestParams::Kind::compression;
  c.test.strain_rate = 2.0;
  c.test.max_strain = 4e-4;
  c.test.ramp_steps = 500;
  c.material.joint.law = JointParams::Law::smooth;
  c.material.joint.friction = 0.2;
  c.material.joint.dilation_deg = 5.0;
  c.dfn = {testing::single_crack_entry(0.008, 40.0)};
  return resolved(c);
}

RunJobResult run_in(const Config& c, const std::filesystem::path& dir, int threads = 0,
                    std::function<bool()> stop = nullptr) {
  RunJobOptions o;
  o.out = dir;
  o.progress = false;
  o.threads = threads;
  o.stop_requested = std::move(stop);
  return run_job(c, o);
}

TEST(SmoothJointRun, StoppedAndResumedRunEqualsUninterruptedRun) {
  const Config c = smooth_compression_config();
  const auto whole = test_dir("smooth_resume_whole"), parts = test_dir("smooth_resume_parts");
  const RunJobResult a = run_in(c, whole);
  const auto summary = nlohmann::json::parse(read_file(whole / "summary.json"));
  EXPECT_GT(summary["contacts_touching_joint"].get<int>(), 0) << "joint contacts must carry load";
  int polls = 0;
  const RunJobResult stopped = run_in(c, parts, 0, [&] { return ++polls == 1200; });
  ASSERT_EQ(stopped.status, RunJobStatus::stopped);
  RunJobOptions o;
  o.progress = false;
  const RunJobResult b = resume_job(parts, o);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.state_hash, b.state_hash);
  for (const char* f :
       {"stress_strain.csv", "particles.csv", "fracture_apertures.csv", "fracture_coupling.csv"})
    EXPECT_EQ(read_file(whole / f), read_file(parts / f)) << f;
}

TEST(SmoothJointRun, StateHashIsIdenticalForOneAndTwoThreads) {
  Config c = smooth_compression_config();
  c.test.max_strain = 2e-4;  // shorter: threading the tiny loops is slow on a loaded machine
  const unsigned long saved = parallel_min();
  set_parallel_min(0);  // thread even the short loops of this small model
  const RunJobResult one = run_in(c, test_dir("smooth_threads_1"), 1);
  const RunJobResult two = run_in(c, test_dir("smooth_threads_2"), 2);
  set_parallel_min(saved);
  EXPECT_GT(one.steps, 1000u);
  EXPECT_EQ(one.state_hash, two.state_hash);
}

// ---------------------------------------------------------------------------------------
// Crack aperture during a run

struct ApertureCsvRow {
  std::uint64_t step;
  double time, mean_opening, max_opening;
  std::int64_t id;
  std::uint64_t pairs;
};

std::vector<ApertureCsvRow> read_apertures(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,time_s,fracture_id,pairs,mean_opening,max_opening,mean_slip,max_abs_slip");
  std::vector<ApertureCsvRow> rows;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string cell[8];
    for (auto& s : cell) std::getline(f, s, ',');
    rows.push_back({std::stoull(cell[0]), std::stod(cell[1]), std::stod(cell[4]),
                    std::stod(cell[5]), std::stoll(cell[2]), std::stoull(cell[3])});
  }
  return rows;
}

TEST(ApertureSeries, OpeningGrowsInATensionRunAcrossTheLoadAndResumeGivesTheSameCsv) {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.01, 0.012, 0.5e-3);
  c.solver.damping = 0.7;
  c.solver.steps = 200000;
  c.test.kind = TestParams::Kind::tension;
  c.test.strain_rate = 2.0;
  c.test.max_strain = 3e-4;
  c.test.ramp_steps = 500;
  c.output.aperture_interval = 100;
  c.dfn = {testing::single_crack_entry(0.006, 0.0)};  // perpendicular to the pull
  c = resolved(c);
  const auto whole = test_dir("aperture_whole"), parts = test_dir("aperture_parts");
  run_in(c, whole);
  const auto rows = read_apertures(whole / "fracture_apertures.csv");
  ASSERT_GE(rows.size(), 10u);
  EXPECT_EQ(rows.front().step, 0u);
  EXPECT_EQ(rows.front().mean_opening, 0.0);  // the insertion geometry
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_GT(rows[k].step, rows[k - 1].step);
    EXPECT_GT(rows[k].time, rows[k - 1].time);
    EXPECT_EQ(rows[k].id, rows[0].id);
    EXPECT_EQ(rows[k].pairs, rows[0].pairs);
    if (rows[k].step % 100 != 0) {
      EXPECT_EQ(k, rows.size() - 1) << "off-interval row only at the end";
    }
  }
  EXPECT_GT(rows[0].pairs, 5u);
  // Opening grows with the load: every sample once loading is under way is above the one before.
  const std::size_t ramp = rows.size() / 3;
  for (std::size_t k = ramp + 1; k < rows.size(); ++k)
    EXPECT_GT(rows[k].mean_opening, rows[k - 1].mean_opening) << "row " << k;
  EXPECT_GT(rows.back().mean_opening, 1e-7);
  EXPECT_GE(rows.back().max_opening, rows.back().mean_opening);
  EXPECT_TRUE(std::filesystem::exists(whole / "fracture_apertures.png"));
  // Same rows, once each, after a stop and a resume (the stop is between two samples).
  int polls = 0;
  ASSERT_EQ(run_in(c, parts, 0, [&] { return ++polls == 1130; }).status, RunJobStatus::stopped);
  const auto partial = read_apertures(parts / "fracture_apertures.csv");
  ASSERT_FALSE(partial.empty());
  EXPECT_LT(partial.size(), rows.size());
  RunJobOptions o;
  o.progress = false;
  resume_job(parts, o);
  EXPECT_EQ(read_file(whole / "fracture_apertures.csv"),
            read_file(parts / "fracture_apertures.csv"));
}

// ---------------------------------------------------------------------------------------
// [material.joint] and [output] aperture_interval

std::string parse_error(std::string_view text) {
  try {
    parse_config(text, "test.toml");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

::testing::Matcher<std::string> names(int line, const std::string& key, const std::string& rule) {
  return AllOf(HasSubstr("test.toml:" + std::to_string(line) + ":"), HasSubstr(" " + key + ": "),
               HasSubstr(rule));
}

TEST(JointParams, SmoothJointKeysParseAndRoundTrip) {
  const Config c = parse_config(
      "[material.joint]\nmodel = \"smooth\"\nfriction = 0.3\nnormal_stiffness = "
      "2e9\nshear_stiffness = 8e8\n"
      "dilation_deg = 7.5\n[output]\naperture_interval = 40\n",
      "test.toml");
  EXPECT_EQ(c.material.joint.law, JointParams::Law::smooth);
  EXPECT_EQ(c.material.joint.friction, 0.3);
  EXPECT_EQ(c.material.joint.normal_stiffness, 2e9);
  EXPECT_EQ(c.material.joint.shear_stiffness, 8e8);
  EXPECT_EQ(c.material.joint.dilation_deg, 7.5);
  EXPECT_EQ(c.output.aperture_interval, 40u);
  EXPECT_EQ(parse_config(to_toml(c), "resolved.toml"), c);
  // Defaults: frictional, stiffness from the contacts, no dilation.
  const Config d = parse_config("", "test.toml");
  EXPECT_EQ(d.material.joint.law, JointParams::Law::frictional);
  EXPECT_FALSE(d.material.joint.normal_stiffness);
  EXPECT_EQ(d.material.joint.dilation_deg, 0.0);
  EXPECT_EQ(parse_config(to_toml(d), "resolved.toml"), d);
  const JointLaw law = joint_law_from(c.material.joint);
  EXPECT_EQ(law.kind, JointLaw::Kind::smooth);
  EXPECT_EQ(law.normal_stiffness, 2e9);
  EXPECT_NEAR(law.tan_dilation, std::tan(7.5 * kPi / 180.0), 1e-15);
}

TEST(JointParams, BadModelNameNegativeStiffnessAndOtherErrors) {
  EXPECT_THAT(parse_error("[material.joint]\nmodel = \"smoth\"\n"),
              names(2, "material.joint.model",
                    "expected one of \"frictional\", \"smooth\", got \"smoth\""));
  EXPECT_THAT(parse_error("[material.joint]\nmodel = 1\n"),
              names(2, "material.joint.model", "expected one of"));
  EXPECT_THAT(
      parse_error(
          "[material.joint]\nmodel = \"smooth\"\nnormal_stiffness = -1e9\nshear_stiffness = 4e8\n"),
      names(3, "material.joint.normal_stiffness",
            "expected a positive number (N/m), got -1000000000"));
  EXPECT_THAT(
      parse_error("[material.joint]\nnormal_stiffness = 1e9\nshear_stiffness = 0\n"),
      names(3, "material.joint.shear_stiffness", "expected a positive number (N/m), got 0"));
  EXPECT_THAT(parse_error("[material.joint]\nnormal_stiffness = 1e9\n"),
              names(2, "material.joint.shear_stiffness", "missing: normal_stiffness is given"));
  EXPECT_THAT(
      parse_error("[material.joint]\nmodel = \"smooth\"\ndilation_deg = 90\n"),
      names(3, "material.joint.dilation_deg", "expected a number in [0, 90) (degrees), got 90"));
  EXPECT_THAT(parse_error("[material.joint]\nmodel = \"smooth\"\ndilation_deg = -1\n"),
              names(3, "material.joint.dilation_deg", "got -1"));
  EXPECT_THAT(parse_error("[material.joint]\ndilation_deg = 5\n"),
              names(2, "material.joint.dilation_deg", "needs the smooth-joint law"));
  EXPECT_THAT(parse_error("[material.joint]\nfriction = -0.1\n"),
              names(2, "material.joint.friction", "expected a number >= 0"));
  EXPECT_THAT(parse_error("[material.joint]\ndilation = 5\n"),
              names(2, "material.joint.dilation",
                    "unknown key; valid keys in [material.joint]: model, friction"));
  EXPECT_THAT(parse_error("[output]\naperture_interval = -5\n"),
              names(2, "output.aperture_interval", "expected an integer >= 0"));
}

}  // namespace
}  // namespace demdfn
