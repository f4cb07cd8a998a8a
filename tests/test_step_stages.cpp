// The stage clock of Model::step (solver/step_stages.hpp): it times every stage of the steps
// taken while it runs, only those, and changes no bit of the results.
#include <gtest/gtest.h>

#include "model_fixtures.hpp"
#include "solver/step_stages.hpp"

namespace demdfn {
namespace {

Model loaded_sample() {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.01, 0.01, 0.25e-3);
  Model m = build_model(c);
  for (std::size_t p = 0; p < m.particles.size(); ++p) m.particles.vy[p] = 1e-3 * m.particles.y[p];
  return m;
}

TEST(StepStages, TimedStepsGiveTheSameBitsAndCountOnlyTimedSteps) {
  Model plain = loaded_sample(), timed = loaded_sample();
  plain.run(30);
  timed.run(10);
  timed.time_stages(true);
  timed.run(15);
  timed.time_stages(false);
  timed.run(5);
  EXPECT_EQ(plain.state_hash(), timed.state_hash());
  const StageTimes& t = timed.stage_times();
  EXPECT_EQ(t.steps, 15u);
  for (double s : t.seconds) EXPECT_GE(s, 0.0);
  EXPECT_GT(t[StepStage::bonds], 0.0);
  EXPECT_GT(t[StepStage::gather], 0.0);
  EXPECT_GT(t[StepStage::motion], 0.0);
  double sum = 0.0;
  for (double s : t.seconds) sum += s;
  EXPECT_DOUBLE_EQ(t.total(), sum);
  timed.reset_stage_times();
  EXPECT_EQ(timed.stage_times().steps, 0u);
  EXPECT_EQ(timed.stage_times().total(), 0.0);
}

TEST(StepStages, EveryStageHasAName) {
  for (std::size_t s = 0; s < kStepStages; ++s)
    EXPECT_STRNE(name_of(static_cast<StepStage>(s)), "?") << s;
}

}  // namespace
}  // namespace demdfn
