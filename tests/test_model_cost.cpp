// The study queue's cost estimate (study/model_cost.hpp): its scaling with the disks, the
// strain rate, the strain limits and the step limit, and the order it gives the paper study's
// presets (the case models, which run about ten times as many steps as a tension model,
// first).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "config/config_parser.hpp"
#include "study/model_cost.hpp"
#include "study/study_kind.hpp"

namespace demdfn {
namespace {

Config preset(StudyKind kind, bool quick) {
  Config c = study_preset(kind, quick);
  validate_config(c, std::string(name_of(kind)));
  return c;
}

Config tension(double rate) {
  Config c;
  c.test.kind = TestParams::Kind::tension;
  c.test.strain_rate = rate;
  c.test.ramp_steps = 0;
  c.solver.steps = 100000000;
  return c;
}

TEST(ModelCost, DisksAreTheSampleAreaOverADisksArea) {
  Config c;
  for (const double r : {0.25e-3, 0.5e-3, 1e-3}) {
    c.packing.radius = r;
    c.sample.width = 0.1;
    c.sample.height = 0.05;
    EXPECT_DOUBLE_EQ(estimated_disks(c), 0.1 * 0.05 / (r * r));
    c.sample.shape = SampleParams::Shape::disc;
    c.sample.diameter = 0.08;
    EXPECT_DOUBLE_EQ(estimated_disks(c), std::numbers::pi * 0.04 * 0.04 / (r * r));
    c.sample.shape = SampleParams::Shape::rectangle;
  }
}

TEST(ModelCost, LoadingStepsGrowAsTheStrainRateAndTheRadiusFall) {
  const double base = estimated_steps(tension(0.5));
  EXPECT_GT(base, 1000.0);
  for (const double f : {0.1, 0.4, 2.0, 5.0}) {
    EXPECT_NEAR(estimated_steps(tension(0.5 * f)), base / f, 1e-9 * base) << f;
    Config c = tension(0.5);
    c.packing.radius *= f;  // the time step follows the radius
    EXPECT_NEAR(estimated_steps(c), base / f, 1e-9 * base) << f;
  }
  // A platen speed v loads at 2 v / L.
  Config v = tension(0.5);
  v.test.platen_velocity = 0.5 * 0.5 * v.sample.height;
  EXPECT_NEAR(estimated_steps(v), base, 1e-9 * base);
  // Equilibration counts in full, the ramp by half.
  Config e = tension(0.5);
  e.test.equilibration_steps = 300;
  e.test.ramp_steps = 2000;
  EXPECT_NEAR(estimated_steps(e), base + 1300.0, 1e-9 * base);
}

TEST(ModelCost, LimitsCapTheSteps) {
  Config c = tension(0.5);
  const double base = estimated_steps(c);
  c.test.max_strain = 1e-6;  // far below where tension ends
  EXPECT_LT(estimated_steps(c), 0.1 * base);
  c.test.max_strain = 1.0;  // above: no effect
  EXPECT_DOUBLE_EQ(estimated_steps(c), base);
  c.solver.steps = 50;
  EXPECT_DOUBLE_EQ(estimated_steps(c), 50.0);
  Config plain;  // no test: the solver's steps
  plain.solver.steps = 1234;
  EXPECT_DOUBLE_EQ(estimated_steps(plain), 1234.0);
  EXPECT_DOUBLE_EQ(estimated_cost(plain), estimated_disks(plain) * 1234.0);
}

TEST(ModelCost, PaperStudyRunsTheCaseModelsFirst) {
  const double single = estimated_cost(preset(StudyKind::single_crack, false));
  const double double_crack = estimated_cost(preset(StudyKind::double_crack, false));
  const double case_1 = estimated_cost(preset(StudyKind::case_1, false));
  const double case_2 = estimated_cost(preset(StudyKind::case_2, false));
  EXPECT_DOUBLE_EQ(single, double_crack);
  // The paper study's runs (steps, disks): single crack 6,740 x 11,443, case 1 63,480 x
  // 11,443, case 2 72,980 x 8,887: 9.4 and 8.4 times the tension model's work.
  EXPECT_GT(case_1, 4.0 * single);
  EXPECT_GT(case_2, 4.0 * single);
  EXPECT_LT(case_1, 20.0 * single);
  EXPECT_LT(case_2, 20.0 * single);
  // The quick case studies stop at 2e-4 with 1 mm disks: cheaper than their full versions.
  EXPECT_LT(estimated_cost(preset(StudyKind::case_1, true)), 0.2 * case_1);
  EXPECT_LT(estimated_cost(preset(StudyKind::case_2, true)), 0.2 * case_2);
}

}  // namespace
}  // namespace demdfn
