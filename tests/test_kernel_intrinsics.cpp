// The kernels written with intrinsics against the portable kernels of solver/step_kernels.hpp,
// which are the plain reading of the laws: every output must have the same bits.
// - AVX-512 bond loop (solver/bond_loop_avx512.hpp): forces, force slots, states and number
//   of failures, for regular and polydisperse packings, bonds in any order, ranges that start
//   anywhere, failures in both modes.
// - AVX-512 contact loop (solver/contact_loop_avx512.hpp): normal and shear forces, slip
//   work and force slots of pairs apart, touching, sticking and sliding.
// - AVX2 gather (solver/gather_avx2.hpp): the summed forces and torques of every particle,
//   with bonds, contacts and walls, any number of each per particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <utility>

#include "core/uniform_array.hpp"
#include "model_fixtures.hpp"
#include "solver/step_kernels.hpp"

namespace demdfn {
namespace {

// Perturbed positions, velocities and bond histories, so that the forces are non-trivial and
// some bonds fail in tension and some in shear; a few bonds already broken.
Model stirred(Model m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double r = m.particles.radius[0];
  for (std::size_t p = 0; p < m.particles.size(); ++p) {
    m.particles.x[p] += 2e-3 * r * unit(rng);
    m.particles.y[p] += 2e-3 * r * unit(rng);
    m.particles.vx[p] = 0.05 * unit(rng);
    m.particles.vy[p] = 0.05 * unit(rng);
    m.particles.omega[p] = 50.0 * unit(rng);
  }
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    m.bonds.fs[k] = 0.7 * m.bonds.shear_limit[k] * unit(rng);
    m.bonds.moment[k] = 1e-4 * unit(rng);
    if (k % 37 == 5) m.bonds.state[k] = BondState::broken_shear;
    if (k % 53 == 7) m.bonds.state[k] = BondState::removed;
  }
  m.time_step = 1e-7;
  return m;
}

// The kernels' views of a model, built from its public fields as Model builds them.
UniformArray uniform(const Column<double>& v) {
  return UniformArray{v.data(), uniform_mask(v)};
}

DiskMotion disks_of(const Model& m) {
  const ParticleStore& p = m.particles;
  return DiskMotion{p.x.data(),  p.y.data(),     p.vx.data(),
                    p.vy.data(), p.omega.data(), static_cast<std::int32_t>(p.size())};
}

BondKernel kernel_of(Model& m) {
  BondStore& b = m.bonds;
  return BondKernel{disks_of(m),
                    uniform(m.particles.radius),
                    b.i.data(),
                    b.j.data(),
                    uniform(b.rest_length),
                    uniform(b.kn),
                    uniform(b.ks),
                    uniform(b.kb),
                    uniform(b.tension_limit),
                    uniform(b.moment_factor),
                    uniform(b.shear_limit),
                    m.time_step,
                    b.tan_friction,
                    b.fn.data(),
                    b.fs.data(),
                    b.moment.data(),
                    b.state.data(),
                    b.force.data()};
}

template <class T>
bool same_bits(const Column<T>& a, const Column<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// Runs both loops on copies of `m` over [begin, end), three times (states carry over), and
// expects identical bits; returns the number of failures counted.
std::uint64_t expect_same_as_generic(const Model& m, std::size_t begin, std::size_t end) {
  Model generic = m, vector = m;
  std::uint64_t failures = 0;
  for (int pass = 0; pass < 3; ++pass) {
    const std::uint64_t g = bond_kernel(kernel_of(generic), begin, end, KernelCode::portable);
    const std::uint64_t v = bond_kernel(kernel_of(vector), begin, end, KernelCode::intrinsics);
    EXPECT_EQ(g, v) << "pass " << pass;
    failures += g;
  }
  EXPECT_TRUE(same_bits(generic.bonds.fn, vector.bonds.fn));
  EXPECT_TRUE(same_bits(generic.bonds.fs, vector.bonds.fs));
  EXPECT_TRUE(same_bits(generic.bonds.moment, vector.bonds.moment));
  EXPECT_TRUE(same_bits(generic.bonds.state, vector.bonds.state));
  const auto& fg = generic.bonds.force;
  const auto& fv = vector.bonds.force;
  EXPECT_TRUE(fg.size() == fv.size() &&
              std::memcmp(fg.data(), fv.data(), fg.size() * sizeof(PairForce)) == 0);
  return failures;
}

std::size_t count_state(const Model& m, BondState s) {
  std::size_t n = 0;
  for (BondState t : m.bonds.state) n += t == s;
  return n;
}

class BondLoopAvx512 : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kBondIntrinsics)
      GTEST_SKIP() << "this build has no AVX-512 bond loop (not a native AVX-512 build)";
  }
};

TEST_F(BondLoopAvx512, HexagonalLatticeSameBitsAsGenericLoop) {
  const Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, 0.012, 0.01, 0.25e-3)),
      1);
  ASSERT_GT(m.bonds.size(), 1000u);
  const std::uint64_t failures = expect_same_as_generic(m, 0, m.bonds.size());
  EXPECT_GT(failures, 0u);  // the failure path is exercised
  // Ranges that start off a block boundary and end in a tail, as thread ranges do.
  expect_same_as_generic(m, 3, m.bonds.size() - 5);
  expect_same_as_generic(m, 101, 118);
}

TEST_F(BondLoopAvx512, PolydispersePackingPerItemConstantsSameBits) {
  const Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::polydisperse, 0.012, 0.012, 0.3e-3)),
      2);
  ASSERT_NE(uniform_mask(m.particles.radius), 0u);  // radii read per disk
  EXPECT_GT(expect_same_as_generic(m, 0, m.bonds.size()), 0u);
}

TEST_F(BondLoopAvx512, ShuffledBondsFallBackToGathersSameBits) {
  // Bonds in random order: the ends of a block span many disks, so the loop gathers.
  Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::square, 0.01, 0.01, 0.25e-3)), 3);
  std::mt19937_64 rng(4);
  for (std::size_t k = m.bonds.size(); k > 1; --k) {
    const std::size_t o = rng() % k;
    std::swap(m.bonds.i[k - 1], m.bonds.i[o]);
    std::swap(m.bonds.j[k - 1], m.bonds.j[o]);
  }
  EXPECT_GT(expect_same_as_generic(m, 0, m.bonds.size()), 0u);
}

TEST_F(BondLoopAvx512, FailureModesAgreeBondByBond) {
  // Large shear histories: many bonds fail in shear, and (stretched) others in tension.
  Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, 0.006, 0.006, 0.25e-3)),
      5);
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    if (k % 3 == 0) m.bonds.fs[k] = 1.5 * m.bonds.shear_limit[k];
    if (k % 3 == 1) m.bonds.rest_length[k] *= 0.99;  // stretched by 1 %
  }
  Model vector = m;
  expect_same_as_generic(m, 0, m.bonds.size());
  bond_kernel(kernel_of(vector), 0, vector.bonds.size(), KernelCode::intrinsics);
  EXPECT_GT(count_state(vector, BondState::broken_shear), 0u);
  EXPECT_GT(count_state(vector, BondState::broken_tension), 0u);
}

// Unbonded polydisperse disks pressed together (the sample shrunk by 0.2 %), with random
// velocities and shear histories: some pairs apart, most touching, some sliding.
Model contact_case(std::uint64_t seed, double shrink) {
  Model m =
      build_model(testing::lattice_config(PackingParams::Kind::polydisperse, 0.01, 0.01, 0.3e-3));
  for (BondState& s : m.bonds.state) s = BondState::broken_tension;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (std::size_t p = 0; p < m.particles.size(); ++p) {
    m.particles.x[p] *= shrink;
    m.particles.y[p] *= shrink;
  }
  m.rebuild_contacts();
  for (std::size_t p = 0; p < m.particles.size(); ++p) {
    m.particles.vx[p] = 0.05 * unit(rng);
    m.particles.vy[p] = 0.05 * unit(rng);
    m.particles.omega[p] = 50.0 * unit(rng);
  }
  for (std::size_t k = 0; k < m.contacts.size(); ++k) {
    m.contacts.fs[k] = 5e3 * unit(rng);  // N: some above the friction limit
    m.contacts.slip_work[k] = std::abs(unit(rng));
  }
  m.time_step = 1e-7;
  return m;
}

ContactKernel contact_kernel_of(Model& m) {
  ContactList& c = m.contacts;
  return ContactKernel{
      disks_of(m),         m.particles.radius.data(), &c,          uniform(c.kn), uniform(c.ks),
      uniform(c.friction), uniform(c.touch_distance), m.time_step, 0.0,           c.force.data()};
}

TEST(ContactLoopAvx512, SameBitsAsPortableLoopApartTouchingSliding) {
  if (!kContactIntrinsics)
    GTEST_SKIP() << "this build has no AVX-512 contact loop (not a native AVX-512 build)";
  for (const double shrink : {0.998, 0.99999}) {
    const Model start = contact_case(7, shrink);
    ASSERT_GT(start.contacts.size(), 500u);
    Model portable = start, vector = start;
    const std::size_t n = start.contacts.size();
    for (const auto& [begin, end] : {std::pair<std::size_t, std::size_t>{0, n}, {5, n - 3}}) {
      contact_kernel<false>(contact_kernel_of(portable), begin, end, KernelCode::portable);
      contact_kernel<false>(contact_kernel_of(vector), begin, end, KernelCode::intrinsics);
    }
    EXPECT_TRUE(same_bits(portable.contacts.fn, vector.contacts.fn)) << shrink;
    EXPECT_TRUE(same_bits(portable.contacts.fs, vector.contacts.fs)) << shrink;
    EXPECT_TRUE(same_bits(portable.contacts.slip_work, vector.contacts.slip_work)) << shrink;
    const auto& fp = portable.contacts.force;
    const auto& fv = vector.contacts.force;
    EXPECT_EQ(std::memcmp(fp.data(), fv.data(), fp.size() * sizeof(PairForce)), 0) << shrink;
    // The cases the masks select between all occur.
    std::size_t apart = 0, touching = 0, slid = 0;
    for (std::size_t k = 0; k < n; ++k) {
      (portable.contacts.fn[k] > 0.0 ? touching : apart)++;
      slid += portable.contacts.slip_work[k] != start.contacts.slip_work[k];
    }
    EXPECT_GT(touching, 100u) << shrink;
    EXPECT_GT(apart, 10u) << shrink;
    EXPECT_GT(slid, 10u) << shrink;
  }
}

// A polydisperse sample with some bonds broken (their pairs become contacts) and walls along
// two sides; every force record holds random values, so that a wrong sign, side or order shows.
Model gather_case(std::uint64_t seed) {
  Model m =
      build_model(testing::lattice_config(PackingParams::Kind::polydisperse, 0.01, 0.01, 0.3e-3));
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (rng() % 4 == 0) m.bonds.state[k] = BondState::broken_tension;
  double x_min = 1e9, y_min = 1e9;
  for (std::size_t p = 0; p < m.particles.size(); ++p)
    x_min = std::min(x_min, m.particles.x[p] - m.particles.radius[p]),
    y_min = std::min(y_min, m.particles.y[p] - m.particles.radius[p]);
  Wall bottom, left;
  bottom.p1 = {-1.0, y_min + 1e-5};
  bottom.p2 = {1.0, y_min + 1e-5};
  left.p1 = {x_min + 1e-5, -1.0};
  left.p2 = {x_min + 1e-5, 1.0};
  m.walls = {bottom, left};
  m.rebuild_contacts();
  auto randomize = [&](auto& records) {
    for (PairForce& f : records) f = {unit(rng), unit(rng), unit(rng), unit(rng)};
  };
  randomize(m.bonds.force);
  randomize(m.contacts.force);
  for (auto* column : {&m.wall_contacts.force_x, &m.wall_contacts.force_y, &m.wall_contacts.torque})
    for (double& v : *column) v = unit(rng);
  return m;
}

// The gather of `m`; a table left out is passed as null (none of its kind), as the model does.
GatherKernel gather_of(Model& m, bool with_bonds, bool with_contacts_and_walls) {
  return GatherKernel{with_bonds ? &m.bonds.incidence : nullptr,
                      m.bonds.force.data(),
                      with_contacts_and_walls ? &m.contacts.incidence : nullptr,
                      m.contacts.force.data(),
                      with_contacts_and_walls ? &m.wall_contacts.incidence : nullptr,
                      m.wall_contacts.force_x.data(),
                      m.wall_contacts.force_y.data(),
                      m.wall_contacts.torque.data(),
                      m.particles.fx.data(),
                      m.particles.fy.data(),
                      m.particles.torque.data()};
}

TEST(GatherAvx2, SameBitsAsPortableGatherWithBondsContactsAndWalls) {
  if (!kGatherIntrinsics) GTEST_SKIP() << "this build has no AVX2 gather (not a native AVX2 build)";
  Model portable = gather_case(6);
  ASSERT_GT(portable.contacts.size(), 100u);
  ASSERT_GT(portable.wall_contacts.size(), 10u);
  std::size_t six = 0, other = 0;  // bond counts per particle: the unrolled case and the loop
  for (std::size_t p = 0; p < portable.particles.size(); ++p)
    (portable.bonds.incidence.offsets[p + 1] - portable.bonds.incidence.offsets[p] == 6 ? six
                                                                                        : other)++;
  EXPECT_GT(six, 10u);
  EXPECT_GT(other, 10u);
  for (const auto& [bonds, others] : {std::pair{true, true}, {false, true}, {true, false}}) {
    Model vector = portable;
    const std::size_t n = portable.particles.size();
    gather_kernel(gather_of(portable, bonds, others), 0, n, KernelCode::portable);
    gather_kernel(gather_of(vector, bonds, others), 0, n, KernelCode::intrinsics);
    EXPECT_TRUE(same_bits(portable.particles.fx, vector.particles.fx)) << bonds << others;
    EXPECT_TRUE(same_bits(portable.particles.fy, vector.particles.fy)) << bonds << others;
    EXPECT_TRUE(same_bits(portable.particles.torque, vector.particles.torque)) << bonds << others;
  }
}

}  // namespace
}  // namespace demdfn
