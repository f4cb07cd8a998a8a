// Determinism across thread counts (a golden-hash comparison, as Box2D does) and the
// divergence guard.
#include <gtest/gtest.h>
#include <omp.h>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "model_fixtures.hpp"
#include "solver/guard.hpp"

namespace demdfn {
namespace {

// A polydisperse sample pulled apart by grips while a wall pushes on one side: bonds break,
// contacts form and slide, walls and grips do work.
Model busy_model() {
  Config c = testing::lattice_config(PackingParams::Kind::polydisperse, 0.012, 0.012, 0.3e-3);
  c.packing.seed = 5;
  c.packing.bond_gap_tolerance = 0.05;
  c.material.bond.tensile_strength = 2e6;
  c.material.bond.cohesion = 4e6;
  c.material.bond.strength_scatter = BondParams::Scatter::weibull;
  c.solver.damping = 0.3;
  GripParams bottom{"bottom", -1e300, 1e300, 0.0, 0.001, {0.0, -0.5}};
  GripParams top{"top", -1e300, 1e300, 0.011, 0.012, {0.0, 0.5}};
  c.grips = {bottom, top};
  WallParams side;
  side.name = "side";
  side.p1 = {0.0, 0.0};
  side.p2 = {0.0, 0.012};
  side.velocity = {0.3, 0.0};
  side.friction = 0.3;
  c.walls = {side};
  return build_model(c);
}

struct RunResult {
  std::uint64_t hash;
  std::size_t cracks;
  std::size_t rebuilds;
};

RunResult run_with_threads(int threads) {
  const int saved = omp_get_max_threads();
  const unsigned long saved_min = parallel_min();
  omp_set_num_threads(threads);
  set_parallel_min(0);  // thread even the short loops of this small model
  Model m = busy_model();
  m.run(1500);
  omp_set_num_threads(saved);
  set_parallel_min(saved_min);
  return {m.state_hash(), m.cracks.size(), m.rebuild_count()};
}

TEST(Determinism, StateHashIsIdenticalForOneAndTwoThreads) {
  const RunResult one = run_with_threads(1);
  const RunResult two = run_with_threads(2);
  EXPECT_GT(one.cracks, 10u) << "the scenario must break bonds to be a meaningful check";
  EXPECT_GT(one.rebuilds, 2u);
  EXPECT_EQ(one.hash, two.hash);
  EXPECT_EQ(one.cracks, two.cracks);
  EXPECT_EQ(one.rebuilds, two.rebuilds);
}

TEST(Determinism, SameSeedSameResultDifferentSeedDifferentPacking) {
  Config c = testing::lattice_config(PackingParams::Kind::polydisperse, 0.01, 0.01, 0.3e-3);
  c.packing.seed = 9;
  const Model a = build_model(c);
  const Model b = build_model(c);
  c.packing.seed = 10;
  const Model d = build_model(c);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_NE(a.state_hash(), d.state_hash());
}

TEST(Guard, TooLargeTimeStepIsStoppedWithStepParticleAndCause) {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.01, 0.01, 0.5e-3);
  c.material.bond.tensile_strength = c.material.bond.cohesion = 1e15;
  Model m = build_model(c);
  m.time_step *= 5.0;  // far beyond the stability limit
  m.particles.vx[0] = 1e-3;
  DivergenceGuard guard;
  try {
    for (int s = 0; s < 2000; ++s) {
      m.step();
      guard.check(m);
    }
    FAIL() << "the guard did not stop a diverging run";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverged at step"), std::string::npos) << msg;
    EXPECT_NE(msg.find("particle"), std::string::npos) << msg;
    EXPECT_NE(msg.find("time step"), std::string::npos) << msg;
  }
}

TEST(Guard, StableDampedRunPassesEveryCheck) {
  Model m = busy_model();
  DivergenceGuard guard;
  for (int s = 0; s < 1500; ++s) {
    m.step();
    if (s % 10 == 0) {
      EXPECT_NO_THROW(guard.check(m)) << "step " << s;
    }
  }
}

}  // namespace
}  // namespace demdfn
