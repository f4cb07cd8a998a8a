#include "study/model_cost.hpp"

#include <algorithm>
#include <numbers>

namespace demdfn {

namespace {

// Where the tests of the paper study ended (axial strain, from the study's logs and the time
// step below: tension about 2.9e-4 at 0.7 of the peak after it, Brazilian 1.3e-3, compression
// 2.8e-3). A single crack's tension model took 6,740 steps, case 2 (Brazilian, at 0.2/s)
// 72,980 and case 1 (compression) 63,480: the old estimate (compression 10, else 1) ran
// case 2 last.
double usual_end_strain(TestParams::Kind kind) {
  switch (kind) {
    case TestParams::Kind::tension:
      return 2.9e-4;
    case TestParams::Kind::brazilian:
      return 1.3e-3;
    case TestParams::Kind::compression:
      return 2.8e-3;
    case TestParams::Kind::none:
      break;
  }
  return 0.0;
}

// The time step over the radius in the paper's material (R = 0.5 mm: 8.7e-8 s).
constexpr double kTimeStepPerRadius = 1.74e-4;  // s/m

double loaded_length(const Config& c) {
  if (c.sample.shape == SampleParams::Shape::disc) return c.sample.diameter;
  return c.sample.height;
}

}  // namespace

double estimated_disks(const Config& c) {
  const double area = c.sample.shape == SampleParams::Shape::disc
                          ? 0.25 * std::numbers::pi * c.sample.diameter * c.sample.diameter
                          : c.sample.width * c.sample.height;
  return area / (c.packing.radius * c.packing.radius);
}

double estimated_steps(const Config& c) {
  const double limit = static_cast<double>(c.solver.steps);
  const TestParams& t = c.test;
  if (t.kind == TestParams::Kind::none) return limit;
  double strain = usual_end_strain(t.kind);
  if (t.max_strain > 0.0) strain = std::min(strain, t.max_strain);
  // Both platens or grips move: the sample shortens at twice one's speed.
  const double rate =
      t.platen_velocity ? 2.0 * *t.platen_velocity / loaded_length(c) : t.strain_rate;
  const double dt = c.solver.time_step.value_or(kTimeStepPerRadius * c.packing.radius);
  const double loading = rate > 0.0 && dt > 0.0 ? strain / (rate * dt) : limit;
  const double steps = static_cast<double>(t.equilibration_steps) +
                       0.5 * static_cast<double>(t.ramp_steps) + loading;
  return std::min(steps, limit);
}

double estimated_cost(const Config& c) {
  return estimated_disks(c) * estimated_steps(c);
}

}  // namespace demdfn
