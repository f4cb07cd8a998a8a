// build_model returns the finished model (its steps run before the time step is set), and the
// model keeps its contact lists up to date when walls are added or a disk is resized.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model_fixtures.hpp"
#include "solver/time_step.hpp"

namespace demdfn {
namespace {

constexpr double kR = 0.5e-3;

Config small_lattice() {
  return testing::lattice_config(PackingParams::Kind::hexagonal, 0.01, 0.01, kR);
}

// A wall through the row of disks nearest the sample's middle, half a radius above their
// centres: those disks hold the wall's stiffness on top of six bonds, more than any other disk.
void wall_through_middle_row(Model& m) {
  const auto& P = m.particles;
  std::size_t middle = 0;
  for (std::size_t p = 0; p < P.size(); ++p)
    if (std::abs(P.y[p] - 0.005) < std::abs(P.y[middle] - 0.005)) middle = p;
  Wall w;
  w.name = "through";
  w.p1 = {0.0, P.y[middle] + 0.5 * kR};
  w.p2 = {0.01, P.y[middle] + 0.5 * kR};
  m.walls.push_back(w);
}

TEST(BuildModel, TheTimeStepIsThatOfTheModelWithItsBoundary) {
  const Config c = small_lattice();
  BuildReport plain_report, walled_report;
  const Model plain = build_model(c, &plain_report);
  BuildSteps steps;
  steps.boundary = wall_through_middle_row;
  const Model walled = build_model(c, &walled_report, steps);

  ASSERT_GT(walled.wall_contacts.size(), 0u) << "the lists hold the boundary's contacts";
  for (const auto* built : {&plain, &walled}) {
    const CriticalStep crit = critical_time_step(*built);  // of the model as returned
    EXPECT_EQ(built->time_step, c.solver.safety * crit.time_step);
  }
  EXPECT_EQ(walled_report.critical_time_step, critical_time_step(walled).time_step);
  EXPECT_TRUE(walled_report.automatic_time_step);
  // The wall's disks are the stiffest: the step is shorter than the plain sample's.
  EXPECT_LT(walled.time_step, plain.time_step);
  EXPECT_EQ(plain_report.critical_time_step, critical_time_step(plain).time_step);
}

TEST(BuildModel, AGivenTimeStepIsKeptAndStepsRunInOrder) {
  Config c = small_lattice();
  c.solver.time_step = 1e-8;
  std::vector<int> order;
  BuildSteps steps;
  steps.insert = [&](Model& m) {
    EXPECT_TRUE(m.walls.empty());
    order.push_back(1);
  };
  steps.boundary = [&](Model& m) {
    order.push_back(2);
    wall_through_middle_row(m);
  };
  BuildReport report;
  const Model m = build_model(c, &report, steps);
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  EXPECT_EQ(m.time_step, 1e-8);
  EXPECT_FALSE(report.automatic_time_step);
}

TEST(ModelUpkeep, WallsAddedAfterTheBuildAreListedAtTheNextStep) {
  Model m = build_model(small_lattice());
  m.compute_forces();
  ASSERT_EQ(m.wall_contacts.size(), 0u);
  wall_through_middle_row(m);  // no request_rebuild: the model notices the new wall
  m.compute_forces();
  std::size_t near = 0;
  const Wall& w = m.walls.back();
  for (std::size_t p = 0; p < m.particles.size(); ++p)
    near += std::abs(m.particles.y[p] - w.p1.y) < m.particles.radius[p] + m.skin;
  EXPECT_GT(near, 5u);
  EXPECT_EQ(m.wall_contacts.size(), near);
}

TEST(ModelUpkeep, AResizedDiskFindsItsNewNeighboursAtTheNextStep) {
  Model m = build_model(small_lattice());
  m.compute_forces();
  const std::size_t k = m.particles.size() / 2;
  const std::size_t before = m.contacts.size();
  // 2.5 r reaches the second ring of the lattice (2 sqrt(3) r away): unbonded candidates.
  const double r = 2.5 * kR;
  m.set_disk(k, r, 25.0 * m.particles.mass[k] / 4.0);
  m.compute_forces();
  EXPECT_EQ(testing::listed_contacts(m), testing::unbonded_candidates(m));
  EXPECT_GT(m.contacts.size(), before);
  EXPECT_EQ(m.particles.inertia[k], 0.5 * m.particles.mass[k] * r * r);
}

}  // namespace
}  // namespace demdfn
