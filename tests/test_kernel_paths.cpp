// Every kernel path (core/instruction_set.hpp: AVX2 and AVX-512, solver/kernels/) against the
// portable kernels, which are the plain reading of the laws: every output must have the same
// bits. Each path runs where this processor runs it; elsewhere its tests skip with a message.
// - bond loop: forces, force slots, states and number of failures, for regular and
//   polydisperse packings, bonds in any order, ranges that start anywhere, failures in both
//   modes, models smaller than a block, block windows found each step or read from the bond
//   list's table;
// - contact loop: normal and shear forces, slip work and force slots of pairs apart,
//   touching, sticking and sliding, and the smooth-joint variant;
// - gather: the summed forces and torques of every particle, with bonds, contacts and walls,
//   any number of each per particle;
// - motion: positions, velocities, damping work and the maxima, with free, fixed and
//   partly fixed disks, shared and per-disk masses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/instruction_set.hpp"
#include "core/uniform_array.hpp"
#include "model_fixtures.hpp"
#include "solver/kernels/step_kernels.hpp"

namespace demdfn {

// Test names and messages show the path's name.
void PrintTo(InstructionSet set, std::ostream* out) {
  *out << name_of(set);
}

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

BondKernel kernel_of(Model& m, bool stream_forces = false, const PairBlockTable* blocks = nullptr) {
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
                    b.force.data(),
                    stream_forces,
                    blocks};
}

template <class T>
bool same_bits(const Column<T>& a, const Column<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

// A path this processor runs, else the test skips.
class KernelPath : public ::testing::TestWithParam<InstructionSet> {
 protected:
  void SetUp() override {
    if (!instruction_set_runs_here(GetParam()))
      GTEST_SKIP() << "this processor does not run the " << name_of(GetParam())
                   << " kernels: it lacks " << instruction_set_needs(GetParam());
  }
  InstructionSet path() const { return GetParam(); }
};

// How the path's bond loop finds the windows of its blocks' ends: each step, or from the
// table of the bond list (pair_block_windows.hpp), as Model runs it.
// (another_path: a table for the other path's blocks, which the loop must not read.)
enum class Windows { found, tabled, another_path };

// Runs the portable loop and the path's on copies of `m` over [begin, end), three times
// (states carry over), and expects identical bits; returns the number of failures counted.
// stream_forces: the path writes its force records with non-temporal stores where aligned.
std::uint64_t expect_same_as_generic(const Model& m, std::size_t begin, std::size_t end,
                                     InstructionSet path, bool stream_forces = false,
                                     Windows windows = Windows::found) {
  Model generic = m, vector = m;
  const int lanes = pair_block_lanes(path);
  const PairBlockTable table =
      windows == Windows::found
          ? PairBlockTable{}
          : pair_block_table(m.bonds.i.data(), m.bonds.j.data(), m.bonds.size(),
                             static_cast<std::int32_t>(m.particles.size()),
                             windows == Windows::tabled ? lanes : 12 - lanes);
  std::uint64_t failures = 0;
  for (int pass = 0; pass < 3; ++pass) {
    const std::uint64_t g = bond_kernel(kernel_of(generic), begin, end, InstructionSet::portable);
    const std::uint64_t v = bond_kernel(kernel_of(vector, stream_forces, &table), begin, end, path);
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

TEST_P(KernelPath, BondsHexagonalLatticeSameBitsAsGenericLoop) {
  const Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, 0.012, 0.01, 0.25e-3)),
      1);
  ASSERT_GT(m.bonds.size(), 1000u);
  // Columns are 64-byte aligned, so the streamed stores run from every start on AVX2 (each
  // 32-byte record is aligned) and from the even ones on AVX-512 (64 bytes); from the odd
  // starts AVX-512 refuses them (not aligned) and stores through the cache.
  ASSERT_EQ(reinterpret_cast<std::uintptr_t>(m.bonds.force.data()) % 64, 0u);
  for (const Windows windows : {Windows::found, Windows::tabled})
    for (const bool streamed : {false, true}) {
      SCOPED_TRACE(::testing::Message()
                   << (streamed ? "streamed force records, " : "cached force records, ")
                   << (windows == Windows::tabled ? "tabled windows" : "windows found"));
      const std::uint64_t failures =
          expect_same_as_generic(m, 0, m.bonds.size(), path(), streamed, windows);
      EXPECT_GT(failures, 0u);  // the failure path is exercised
      // Ranges that start off a block boundary (the table is then not read) or on one, and
      // end in a tail, as thread ranges do.
      for (std::size_t begin : {1, 3, 6, 8, 64, 101})
        for (std::size_t length : {0, 1, 5, 17, 64})
          expect_same_as_generic(m, begin, std::min(m.bonds.size(), begin + length), path(),
                                 streamed, windows);
      expect_same_as_generic(m, 3, m.bonds.size() - 5, path(), streamed, windows);
      expect_same_as_generic(m, 64, m.bonds.size() - 5, path(), streamed, windows);
    }
  expect_same_as_generic(m, 0, m.bonds.size(), path(), false, Windows::another_path);
}

TEST_P(KernelPath, BondsPolydispersePackingPerItemConstantsSameBits) {
  const Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::polydisperse, 0.012, 0.012, 0.3e-3)),
      2);
  ASSERT_NE(uniform_mask(m.particles.radius), 0u);  // radii read per disk
  for (const Windows windows : {Windows::found, Windows::tabled})
    EXPECT_GT(expect_same_as_generic(m, 0, m.bonds.size(), path(), false, windows), 0u);
}

TEST_P(KernelPath, BondsShuffledBondsFallBackToGathersSameBits) {
  // Bonds in random order: the ends of a block span many disks, so the loop gathers.
  Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::square, 0.01, 0.01, 0.25e-3)), 3);
  std::mt19937_64 rng(4);
  for (std::size_t k = m.bonds.size(); k > 1; --k) {
    const std::size_t o = rng() % k;
    std::swap(m.bonds.i[k - 1], m.bonds.i[o]);
    std::swap(m.bonds.j[k - 1], m.bonds.j[o]);
  }
  for (const Windows windows : {Windows::found, Windows::tabled})
    EXPECT_GT(expect_same_as_generic(m, 0, m.bonds.size(), path(), false, windows), 0u);
}

TEST_P(KernelPath, BondsFailureModesAgreeBondByBond) {
  // Large shear histories: many bonds fail in shear, and (stretched) others in tension.
  Model m = stirred(
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, 0.006, 0.006, 0.25e-3)),
      5);
  for (std::size_t k = 0; k < m.bonds.size(); ++k) {
    if (k % 3 == 0) m.bonds.fs[k] = 1.5 * m.bonds.shear_limit[k];
    if (k % 3 == 1) m.bonds.rest_length[k] *= 0.99;  // stretched by 1 %
  }
  Model vector = m;
  expect_same_as_generic(m, 0, m.bonds.size(), path());
  expect_same_as_generic(m, 0, m.bonds.size(), path(), false, Windows::tabled);
  bond_kernel(kernel_of(vector), 0, vector.bonds.size(), path());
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

ContactKernel contact_kernel_of(Model& m, bool stream_forces = false) {
  ContactList& c = m.contacts;
  return ContactKernel{
      disks_of(m),         m.particles.radius.data(), &c,          uniform(c.kn), uniform(c.ks),
      uniform(c.friction), uniform(c.touch_distance), m.time_step, 0.0,           c.force.data(),
      stream_forces};
}

TEST_P(KernelPath, ContactsSameBitsAsPortableLoopApartTouchingSliding) {
  for (const double shrink : {0.998, 0.99999}) {
    const Model start = contact_case(7, shrink);
    ASSERT_GT(start.contacts.size(), 500u);
    Model portable = start, vector = start;
    const std::size_t n = start.contacts.size();
    // Each range runs on the state the one before left; the last two write their records with
    // non-temporal stores (aligned from contact 0 and from contact 8).
    for (const auto& [begin, end, streamed] :
         {std::tuple<std::size_t, std::size_t, bool>{0, n, false},
          {5, n - 3, false},
          {8, n - 3, true},
          {0, n, true}}) {
      contact_kernel(contact_kernel_of(portable), begin, end, false, InstructionSet::portable);
      contact_kernel(contact_kernel_of(vector, streamed), begin, end, false, path());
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

TEST_P(KernelPath, GatherSameBitsAsPortableWithBondsContactsAndWalls) {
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
    gather_kernel(gather_of(portable, bonds, others), 0, n, InstructionSet::portable);
    gather_kernel(gather_of(vector, bonds, others), 0, n, path());
    EXPECT_TRUE(same_bits(portable.particles.fx, vector.particles.fx)) << bonds << others;
    EXPECT_TRUE(same_bits(portable.particles.fy, vector.particles.fy)) << bonds << others;
    EXPECT_TRUE(same_bits(portable.particles.torque, vector.particles.torque)) << bonds << others;
  }
}

TEST_P(KernelPath, BondsOfModelsSmallerThanABlockSameBits) {
  // Three and five disks: fewer than an AVX-512 block's 8 lanes (and an AVX2 block's 4).
  for (const double width : {1.1e-3, 2.1e-3}) {
    const Model m = stirred(
        build_model(testing::lattice_config(PackingParams::Kind::square, width, 1.0e-3, 0.25e-3)),
        8);
    ASSERT_GT(m.bonds.size(), 0u);
    expect_same_as_generic(m, 0, m.bonds.size(), path());
  }
}

TEST_P(KernelPath, SmoothJointContactsSameBitsAsPortableLoop) {
  // Half the pairs joint, each with its own plane: the smooth-joint variant of the loop.
  Model start = contact_case(9, 0.998);
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  for (std::size_t k = 0; k < start.contacts.size(); k += 2) {
    const double a = angle(rng);
    start.contacts.kind[k] = ContactKind::joint;
    start.contacts.joint_nx[k] = std::cos(a);
    start.contacts.joint_ny[k] = std::sin(a);
    start.contacts.joint_touch[k] = start.contacts.touch_distance[k];
  }
  Model portable = start, vector = start;
  const std::size_t n = start.contacts.size();
  auto with_dilation = [](ContactKernel K) {
    K.tan_dilation = 0.1;
    return K;
  };
  contact_kernel(with_dilation(contact_kernel_of(portable)), 0, n, true, InstructionSet::portable);
  contact_kernel(with_dilation(contact_kernel_of(vector)), 0, n, true, path());
  EXPECT_TRUE(same_bits(portable.contacts.fn, vector.contacts.fn));
  EXPECT_TRUE(same_bits(portable.contacts.fs, vector.contacts.fs));
  EXPECT_TRUE(same_bits(portable.contacts.dilation, vector.contacts.dilation));
  EXPECT_TRUE(same_bits(portable.contacts.slip_work, vector.contacts.slip_work));
  const auto& fp = portable.contacts.force;
  const auto& fv = vector.contacts.force;
  EXPECT_EQ(std::memcmp(fp.data(), fv.data(), fp.size() * sizeof(PairForce)), 0);
}

// Random forces and velocities (some exactly zero, so that the damping's sign is 0), disks
// free, fixed or fixed in some directions; masses per disk or shared.
Model motion_case(std::uint64_t seed, bool polydisperse) {
  Model m = build_model(testing::lattice_config(
      polydisperse ? PackingParams::Kind::polydisperse : PackingParams::Kind::hexagonal, 0.01, 0.01,
      0.3e-3));
  m.rebuild_contacts();  // positions at the last rebuild
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  ParticleStore& P = m.particles;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const bool still = rng() % 7 == 0;
    P.vx[p] = still ? 0.0 : 0.05 * unit(rng);
    P.vy[p] = 0.05 * unit(rng);
    P.omega[p] = still ? 0.0 : 50.0 * unit(rng);
    P.fx[p] = rng() % 11 == 0 ? 0.0 : 10.0 * unit(rng);
    P.fy[p] = 10.0 * unit(rng);
    P.torque[p] = 1e-3 * unit(rng);
    P.fixed[p] = static_cast<std::uint8_t>(rng() % 5 == 0 ? rng() % 8 : 0);
    P.x[p] += 1e-6 * unit(rng);
  }
  m.damping = 0.7;
  m.time_step = 1e-7;
  m.damping_work.assign(P.size(), 0.0);
  return m;
}

MotionKernel motion_kernel_of(Model& m, const std::vector<double>& x_ref,
                              const std::vector<double>& y_ref) {
  ParticleStore& P = m.particles;
  return MotionKernel{
      P.x.data(),        P.y.data(),      P.theta.data(),        P.vx.data(),
      P.vy.data(),       P.omega.data(),  m.damping_work.data(), P.fx.data(),
      P.fy.data(),       P.torque.data(), uniform(P.inv_mass),   uniform(P.inv_inertia),
      uniform(P.radius), P.fixed.data(),  x_ref.data(),          y_ref.data(),
      m.time_step,       m.damping};
}

TEST_P(KernelPath, MotionSameBitsAsPortableLoop) {
  for (const bool polydisperse : {false, true}) {
    const Model start = motion_case(11, polydisperse);
    const std::vector<double> x_ref(start.particles.x.begin(), start.particles.x.end());
    const std::vector<double> y_ref(start.particles.y.begin(), start.particles.y.end());
    ASSERT_EQ(uniform_mask(start.particles.inv_mass) != 0, polydisperse);
    Model portable = start, vector = start;
    const std::size_t n = start.particles.size();
    for (const auto& [begin, end] :
         {std::pair<std::size_t, std::size_t>{0, n}, {3, n - 5}, {7, 8}}) {
      const MotionMaxima mp = motion_kernel(motion_kernel_of(portable, x_ref, y_ref), begin, end,
                                            InstructionSet::portable);
      const MotionMaxima mv =
          motion_kernel(motion_kernel_of(vector, x_ref, y_ref), begin, end, path());
      EXPECT_EQ(std::memcmp(&mp, &mv, sizeof mp), 0) << polydisperse << " " << begin;
      EXPECT_GT(mp.displacement2, 0.0);
    }
    const ParticleStore &P = portable.particles, &V = vector.particles;
    for (const auto& [p, v] : {std::pair{&P.x, &V.x},
                               {&P.y, &V.y},
                               {&P.theta, &V.theta},
                               {&P.vx, &V.vx},
                               {&P.vy, &V.vy},
                               {&P.omega, &V.omega}})
      EXPECT_TRUE(same_bits(*p, *v)) << polydisperse;
    EXPECT_TRUE(same_bits(portable.damping_work, vector.damping_work)) << polydisperse;
    // A NaN velocity (a blown-up model) makes the step ratio infinite on every path, inside a
    // block and in the tail, and its NaN displacement is ignored by the maximum, as
    // std::max(m, NaN) ignores it.
    for (const std::size_t bad : {std::size_t{9}, n - 2}) {
      portable.particles.vx[bad] = vector.particles.vx[bad] = std::nan("");
      const MotionMaxima mp =
          motion_kernel(motion_kernel_of(portable, x_ref, y_ref), 0, n, InstructionSet::portable);
      const MotionMaxima mv = motion_kernel(motion_kernel_of(vector, x_ref, y_ref), 0, n, path());
      EXPECT_EQ(mp.step_ratio2, std::numeric_limits<double>::infinity());
      EXPECT_EQ(std::memcmp(&mp, &mv, sizeof mp), 0) << polydisperse << " " << bad;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Paths, KernelPath,
                         ::testing::Values(InstructionSet::avx2, InstructionSet::avx512),
                         [](const ::testing::TestParamInfo<InstructionSet>& param) {
                           return std::string(name_of(param.param));
                         });

TEST(InstructionSet, NamesRoundTripAndUnknownNamesAreRefused) {
  for (InstructionSet s : all_instruction_sets())
    EXPECT_EQ(instruction_set_from_name(name_of(s)), s);
  EXPECT_FALSE(instruction_set_from_name("sse2"));
  EXPECT_FALSE(instruction_set_from_name("AVX2"));
  try {
    set_kernel_instruction_set("avx1024", "--isa");
    FAIL() << "an unknown name was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--isa = 'avx1024': unknown instruction set"),
              std::string::npos)
        << e.what();
  }
}

TEST(InstructionSet, EachPathIsForcedWhereItRunsAndRefusedWhereNot) {
  const InstructionSet before = kernel_instruction_set();
  EXPECT_TRUE(instruction_set_runs_here(InstructionSet::portable));
  for (InstructionSet s : all_instruction_sets()) {
    if (instruction_set_runs_here(s)) {
      set_kernel_instruction_set(s);
      EXPECT_EQ(kernel_instruction_set(), s);
      continue;
    }
    try {
      set_kernel_instruction_set(s);
      ADD_FAILURE() << name_of(s) << " was forced on a processor that does not run it";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name_of(s)), std::string::npos) << e.what();
    }
  }
  set_kernel_instruction_set(before);
}

}  // namespace
}  // namespace demdfn
