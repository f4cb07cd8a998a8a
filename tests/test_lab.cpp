// Laboratory tests: elastic constants from compression and tension tests against the
// closed form of SPEC §9, the quasi-static check, strength scaling, the Brazilian test,
// the effect of a crack, measurement stages and bit-identical resumption.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint.hpp"
#include "job/run_job.hpp"
#include "lab/test_curve.hpp"
#include "model_fixtures.hpp"

namespace demdfn {
namespace {

using testing::read_file;
using testing::test_dir;

Config lab_config(TestParams::Kind kind, double width, double height) {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, width, height, 0.5e-3);
  c.solver.damping = 0.7;
  c.solver.steps = 200000;
  c.test.kind = kind;
  if (kind == TestParams::Kind::brazilian) {
    c.sample.shape = SampleParams::Shape::disc;
    c.sample.diameter = width;
  }
  return c;
}

nlohmann::json run(const Config& c, const std::string& name) {
  RunJobOptions o;
  o.out = test_dir(name);
  o.progress = false;
  run_job(c, o);
  return nlohmann::json::parse(read_file(o.out / "summary.json"));
}

double hex_youngs_modulus(double kn, double ks) {
  return 2.0 * std::sqrt(3.0) * kn * (kn + ks) / (3.0 * kn + ks);
}
double hex_poisson_ratio(double kn, double ks) {
  return (kn - ks) / (3.0 * kn + ks);
}

void expect_elastic_constants(TestParams::Kind kind, const std::string& name) {
  Config c = lab_config(kind, 0.02, 0.04);  // 2:1, so that the ends do not disturb the gauge
  c.test.max_strain = 6e-4;                 // elastic range only
  const auto s = run(c, name);
  // Per-link kn = E_c t for equal radii (deformability method), ks = kn / 2.5.
  const double kn = 20e9, ks = kn / 2.5;
  EXPECT_NEAR(s["youngs_modulus_pa"].get<double>() / hex_youngs_modulus(kn, ks), 1.0, 0.02);
  EXPECT_NEAR(s["poisson_ratio"].get<double>() / hex_poisson_ratio(kn, ks), 1.0, 0.02);
  EXPECT_GT(s["test"]["modulus_fit_points"].get<int>(), 20);
}

TEST(LabTest, CompressionGivesHexLatticeElasticConstants) {
  expect_elastic_constants(TestParams::Kind::compression, "lab_compression");
}

TEST(LabTest, TensionGivesHexLatticeElasticConstants) {
  expect_elastic_constants(TestParams::Kind::tension, "lab_tension");
}

TEST(LabTest, DefaultLoadingRateIsQuasiStaticBeforeThePeak) {
  for (auto kind : {TestParams::Kind::tension, TestParams::Kind::compression}) {
    Config c = lab_config(kind, 0.02, 0.02);
    c.test.post_peak_fraction = 0.5;
    c.test.max_strain = 0.01;
    const auto s = run(c, "lab_quasi_static");
    EXPECT_TRUE(s["test"]["has_peak"].get<bool>());
    EXPECT_LT(s["test"]["max_force_mismatch_before_peak"].get<double>(), 0.05);
    EXPECT_GT(s["cracks"]["total"].get<int>(), 0) << "the test must reach failure";
  }
}

TEST(LabTest, TensileStrengthScalesLinearlyWithBondStrength) {
  double peaks[2];
  const double strengths[2] = {10e6, 20e6};
  for (int k = 0; k < 2; ++k) {
    Config c = lab_config(TestParams::Kind::tension, 0.02, 0.02);
    c.material.bond.tensile_strength = strengths[k];
    c.material.bond.cohesion = 200e6;  // failure in tension
    c.test.post_peak_fraction = 0.5;
    peaks[k] = run(c, "lab_strength")["peak_stress_pa"].get<double>();
  }
  EXPECT_NEAR(peaks[1] / peaks[0], 2.0, 0.04);
}

TEST(LabTest, BrazilianStrengthFromTheFormulaAndCracksAlongTheLoadedDiameter) {
  Config c = lab_config(TestParams::Kind::brazilian, 0.03, 0.03);
  c.test.post_peak_fraction = 0.6;
  const auto dir = test_dir("lab_brazilian");
  RunJobOptions o;
  o.out = dir;
  o.progress = false;
  run_job(c, o);
  const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));
  // sigma_t = 2 F / (pi D t) with F the mean platen force at the peak (stress_strain.csv).
  const double peak = s["tensile_strength_pa"].get<double>();
  EXPECT_GT(peak, 0.0);
  std::istringstream csv(read_file(dir / "stress_strain.csv"));
  std::string line;
  std::getline(csv, line);
  double best_force = 0.0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    best_force = std::max(best_force, 0.5 * (v[7] + v[8]));  // force_top, force_bottom
  }
  const double diameter = s["test"]["width_m"].get<double>();
  EXPECT_NEAR(peak, 2.0 * best_force / (M_PI * diameter * 1.0), 1e-9 * peak);
  // The first cracks form near the loaded (vertical) diameter, as in laboratory tests.
  std::istringstream cracks(read_file(dir / "cracks.csv"));
  std::getline(cracks, line);
  int first = 0, central = 0;
  while (first < 20 && std::getline(cracks, line)) {
    std::stringstream ss(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    const double x = std::stod(cells[2]);
    ++first;
    central += std::abs(x - 0.015) < 0.25 * 0.03;
  }
  ASSERT_EQ(first, 20);
  EXPECT_GE(central, 15) << "of the first 20 crack events, " << central
                         << " lie in the central band";
}

TEST(LabTest, HorizontalCrackLowersTensilePeakVerticalMuchLess) {
  auto peak_with = [&](int dip) {
    Config c = lab_config(TestParams::Kind::tension, 0.02, 0.02);
    c.test.post_peak_fraction = 0.5;
    if (dip >= 0) c.dfn = {testing::single_crack_entry(0.008, dip)};
    const auto s = run(c, "lab_crack");
    if (dip >= 0) {
      EXPECT_GT(s["removed_links"].get<int>(), 5);
    }
    return s["peak_stress_pa"].get<double>();
  };
  const double intact = peak_with(-1), horizontal = peak_with(0), vertical = peak_with(90);
  // Loading along y: a crack normal to the load (horizontal) weakens the sample, one
  // parallel to it (vertical) hardly.
  EXPECT_LT(horizontal, 0.85 * intact);
  EXPECT_GT(vertical, horizontal);
  EXPECT_LT(intact - vertical, 0.5 * (intact - horizontal));
}

TEST(LabTest, MeasurementStagesAreSavedWhereConfigured) {
  Config c = lab_config(TestParams::Kind::tension, 0.02, 0.02);
  c.test.post_peak_fraction = 0.5;
  c.stages = {
      {"start", StageParams::Kind::initial, 0.0},  {"half", StageParams::Kind::pre_peak, 0.5},
      {"top", StageParams::Kind::peak, 0.0},       {"after", StageParams::Kind::post_peak, 0.8},
      {"strain", StageParams::Kind::strain, 1e-4}, {"last", StageParams::Kind::end, 0.0}};
  const auto dir = test_dir("lab_stages");
  RunJobOptions o;
  o.out = dir;
  o.progress = false;
  run_job(c, o);
  const auto s = nlohmann::json::parse(read_file(dir / "summary.json"));
  const double peak = s["peak_stress_pa"].get<double>();
  auto stage = [&](const std::string& name) {
    for (const char* f : {"particles.csv", "bonds.csv", "particles.vtu", "state.bin"})
      EXPECT_TRUE(std::filesystem::exists(dir / "stages" / name / f)) << name << "/" << f;
    return nlohmann::json::parse(read_file(dir / "stages" / name / "stage.json"));
  };
  EXPECT_EQ(stage("start")["step"].get<int>(), 0);
  EXPECT_NEAR(stage("top")["axial_stress_pa"].get<double>(), peak, 1e-9 * peak);
  const auto half = stage("half");
  EXPECT_GE(half["axial_stress_pa"].get<double>(), 0.5 * peak);
  EXPECT_LT(half["axial_stress_pa"].get<double>(), 0.56 * peak);  // first record above half
  EXPECT_LT(half["step"].get<int>(), stage("top")["step"].get<int>());
  const auto after = stage("after");
  EXPECT_LE(after["axial_stress_pa"].get<double>(), 0.8 * peak);
  EXPECT_GT(after["step"].get<int>(), stage("top")["step"].get<int>());
  EXPECT_GE(stage("strain")["axial_strain"].get<double>(), 1e-4);
  EXPECT_EQ(stage("last")["step"].get<int>(), s["steps"].get<int>());
}

TEST(LabTest, StoppedAndResumedTestEqualsUninterruptedTest) {
  Config c = lab_config(TestParams::Kind::tension, 0.02, 0.02);
  c.test.post_peak_fraction = 0.5;
  c.stages = {{"half", StageParams::Kind::pre_peak, 0.5}, {"top", StageParams::Kind::peak, 0.0}};
  const auto whole = test_dir("lab_resume_whole"), parts = test_dir("lab_resume_parts");
  RunJobOptions o;
  o.progress = false;
  o.out = whole;
  const RunJobResult a = run_job(c, o);
  o.out = parts;
  int polls = 0;
  o.stop_requested = [&]() { return ++polls == 1500; };  // stop part-way, before the peak
  const RunJobResult stopped = run_job(c, o);
  ASSERT_EQ(stopped.status, RunJobStatus::stopped);
  o.stop_requested = nullptr;
  const RunJobResult b = resume_job(parts, o);
  EXPECT_EQ(a.state_hash, b.state_hash);
  for (const char* f : {"stress_strain.csv", "cracks.csv", "particles.csv",
                        "stages/half/particles.csv", "stages/top/bonds.csv"})
    EXPECT_EQ(read_file(whole / f), read_file(parts / f)) << f;
}

// The model a state file or checkpoint holds (the model is the first part of either).
Model model_in(const std::filesystem::path& file) {
  const auto bytes = read_checkpoint(file.string(), 0);
  BinaryReader r(bytes.data(), bytes.size());
  Model m;
  m.load(r);
  return m;
}

TEST(LabTest, PeakStageIsTheRunsStateAtThePeakRow) {
  // The peak stage is replayed from a state kept up to 100 steps before the peak
  // (LabTest::before_peak_): it must be the state the run itself had at the peak row, here
  // read from a checkpoint of the same run stopped at that step.
  Config c = lab_config(TestParams::Kind::tension, 0.02, 0.02);
  c.test.post_peak_fraction = 0.8;
  c.stages = {{"top", StageParams::Kind::peak, 0.0}};
  RunJobOptions o;
  o.progress = false;
  o.out = test_dir("lab_peak_whole");
  run_job(c, o);
  const auto top = nlohmann::json::parse(read_file(o.out / "stages/top/stage.json"));
  const int peak_step = top["step"].get<int>();
  ASSERT_GT(peak_step, 300);  // several snapshots and a replay before the peak
  const Model at_peak = model_in(o.out / "stages/top/state.bin");
  EXPECT_EQ(at_peak.step_count, static_cast<std::uint64_t>(peak_step));
  o.out = test_dir("lab_peak_stopped");
  int polls = 0;
  o.stop_requested = [&]() { return ++polls == peak_step + 1; };  // before step peak_step + 1
  ASSERT_EQ(run_job(c, o).status, RunJobStatus::stopped);
  const Model stopped = model_in(o.out / "checkpoint.bin");
  ASSERT_EQ(stopped.step_count, static_cast<std::uint64_t>(peak_step));
  EXPECT_EQ(at_peak.state_hash(), stopped.state_hash());
}

TEST(LabTest, StagesAreMeasuredWithTheConfiguredWindows) {
  Config c = lab_config(TestParams::Kind::tension, 0.03, 0.03);
  c.test.max_strain = 1e-4;
  c.stages = {{"start", StageParams::Kind::initial, 0.0}};
  c.dfn = {testing::single_crack_entry(0.012, 0.0)};
  c.measure.window_ratios = {0.6, 1.0};
  const auto dir = test_dir("lab_measure");
  RunJobOptions o;
  o.out = dir;
  o.progress = false;
  run_job(c, o);
  const auto stage = dir / "stages" / "start";
  for (const char* f : {"maps/coordination_rw0.60.csv", "maps/coordination_rw0.60.png",
                        "maps/coordination_rw0.60.vti", "maps/coordination_rw1.00.csv",
                        "window_sweep.csv", "window_sweep.png", "window_sweep.json"})
    EXPECT_TRUE(std::filesystem::exists(stage / f)) << f;
  const auto sweep = nlohmann::json::parse(read_file(stage / "window_sweep.json"));
  ASSERT_EQ(sweep["points"].size(), 2u);
  const auto& smallest = sweep["points"][0];
  EXPECT_EQ(smallest["cracks"].size(), 1u) << "one crack found, no false positives at the boundary";
  // Within one window spacing (2 R_w) of the true length.
  const double spacing = 2.0 * smallest["radius_m"].get<double>();
  EXPECT_LE(smallest["dfn_relative_length_error"].get<double>(), spacing / 0.012 + 1e-9);
  EXPECT_TRUE(smallest["missed_fracture_ids"].empty());
}

TEST(TestCurve, ModuliPeakAndMismatchOfASyntheticCurve) {
  std::vector<CurveRow> rows;
  const double e = 30e9, nu = 0.2;
  for (int k = 0; k <= 100; ++k) {
    CurveRow r;
    r.step = static_cast<std::uint64_t>(k);
    const double strain = 1e-5 * k;
    r.axial_strain = r.gauge_axial_strain = strain;
    r.gauge_lateral_strain = -nu * strain;
    r.axial_stress = r.gauge_axial_stress =
        k <= 80 ? e * strain : e * 8e-4 * (1.0 - 0.02 * (k - 80));
    r.force_top = r.axial_stress * 1.02;
    r.force_bottom = r.axial_stress * 0.98;
    rows.push_back(r);
  }
  const CurveResults res = analyse_curve(rows, 0.1, 0.5);
  ASSERT_TRUE(res.has_peak);
  EXPECT_EQ(res.peak_step, 80u);
  EXPECT_NEAR(res.youngs_modulus / e, 1.0, 1e-12);
  EXPECT_NEAR(res.poisson_ratio, nu, 1e-12);
  EXPECT_NEAR(res.max_force_mismatch, 0.04, 1e-12);
  EXPECT_NEAR(brazilian_tensile_strength(1000.0, 0.05, 1.0), 2000.0 / (M_PI * 0.05), 1e-9);
}

}  // namespace
}  // namespace demdfn
