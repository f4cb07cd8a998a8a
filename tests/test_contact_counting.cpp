// Per-particle contact counts: hand-computed counts for every rule on a small hand-built
// model, and an independent brute-force O(N^2) recount on a random configuration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "measure/contact_counting.hpp"
#include "solver/model.hpp"

namespace demdfn {
namespace {

// Bonds made when the disks just touched (rest length r_a + r_b), so that a pair whose bond is
// gone touches exactly when the disks overlap.
void add_bond(Model& m, std::int32_t a, std::int32_t b, BondState state) {
  const double rest = m.particles.radius[a] + m.particles.radius[b];
  m.bonds.add(a, b, rest, 1e6, 4e5, 1.0, 2.0, 1.0, 0.5, 1e6, 2e6);
  m.bonds.state.back() = state;
}

void add_joint(Model& m, std::int32_t a, std::int32_t b) {
  m.joints.add({Model::pair_key(a, b)});
}

// Coordinates are dyadic so that every distance below is exact in binary.
//   P0 (0, 0)         bond b0 intact with P1 (exactly zero overlap: the bond still counts)
//   P1 (2, 0)         bond b1 to P2 broken in tension, overlapping by 0.125: regular touching
//   P2 (3.875, 0)
//   P3 (0, 1.875)     unbonded, overlaps P0 by 0.125: regular touching
//   P4 (2, 1.9375)    bond b2 to P1 removed (joint pair), overlaps P1 by 0.0625: joint touching
//   P5 (-2, 0)        bond b4 to P0 broken in shear, exactly zero overlap: nothing counts
//   P6 (5, 2.5)       bond b3 to P2 removed (joint pair), apart: nothing counts
//   P7 (10, 10)       isolated
//   wall A: y = -0.875 for x in [-0.5, 2.5] overlaps P0 and P1 by 0.125
//   wall B: x = 4.875 for y in [-1, 1], exactly touching P2 (zero overlap): not counted
Model hand_built_model() {
  Model m;
  const double pts[8][2] = {{0, 0},      {2, 0},  {3.875, 0}, {0, 1.875},
                            {2, 1.9375}, {-2, 0}, {5, 2.5},   {10, 10}};
  for (int p = 0; p < 8; ++p) m.particles.add(pts[p][0], pts[p][1], p == 7 ? 0.5 : 1.0, 2650, 1);
  add_bond(m, 0, 1, BondState::intact);
  add_bond(m, 1, 2, BondState::broken_tension);
  add_bond(m, 1, 4, BondState::removed);
  add_bond(m, 2, 6, BondState::removed);
  add_bond(m, 0, 5, BondState::broken_shear);
  m.bonds.build_incidence(m.particles.size());
  add_joint(m, 1, 4);
  add_joint(m, 2, 6);
  Wall a;
  a.name = "A";
  a.p1 = {-0.5, -0.875};
  a.p2 = {2.5, -0.875};
  Wall b;
  b.name = "B";
  b.p1 = {4.875, -1};
  b.p2 = {4.875, 1};
  m.walls = {a, b};
  m.skin = 0.25;
  m.rebuild_contacts();
  return m;
}

using Counts = std::vector<std::int32_t>;

TEST(ContactCounting, HandBuiltModelEveryRule) {
  const Model m = hand_built_model();
  EXPECT_EQ(contact_counts(m), (Counts{2, 2, 1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule::paper()), (Counts{2, 2, 1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule::bonds_only()), (Counts{1, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule::touching_only()), (Counts{1, 1, 1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule::with_joints()), (Counts{2, 3, 1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule::with_walls()), (Counts{3, 3, 1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule{true, true, true, true}), (Counts{3, 4, 1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule{false, false, true, false}),
            (Counts{0, 1, 0, 0, 1, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule{false, false, false, true}),
            (Counts{1, 1, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(contact_counts(m, CountRule{false, false, false, false}), Counts(8, 0));
}

TEST(ContactCounting, TouchingPairsAndWallsListed) {
  const Model m = hand_built_model();
  const auto pairs = touching_pairs(m);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0].i, 0);
  EXPECT_EQ(pairs[0].j, 3);
  EXPECT_EQ(pairs[0].kind, ContactKind::regular);
  EXPECT_EQ(pairs[0].overlap, 0.125);
  EXPECT_EQ(pairs[1].i, 1);
  EXPECT_EQ(pairs[1].j, 2);
  EXPECT_EQ(pairs[1].kind, ContactKind::regular);
  EXPECT_EQ(pairs[1].overlap, 0.125);
  EXPECT_EQ(pairs[2].i, 1);
  EXPECT_EQ(pairs[2].j, 4);
  EXPECT_EQ(pairs[2].kind, ContactKind::joint);
  EXPECT_EQ(pairs[2].overlap, 0.0625);
  const auto walls = touching_walls(m);
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].wall, 0);
  EXPECT_EQ(walls[0].particle, 0);
  EXPECT_EQ(walls[0].overlap, 0.125);
  EXPECT_EQ(walls[1].wall, 0);
  EXPECT_EQ(walls[1].particle, 1);
}

TEST(ContactCounting, AgreesWithContactListAfterForceEvaluation) {
  // After a force evaluation at the same positions, the touching pairs are exactly the listed
  // contacts with fn > 0, with the same kind.
  Model m = hand_built_model();
  m.time_step = 1e-6;
  m.compute_forces();
  std::vector<std::pair<std::int32_t, std::int32_t>> listed;
  for (std::size_t k = 0; k < m.contacts.size(); ++k)
    if (m.contacts.fn[k] > 0.0) {
      listed.emplace_back(m.contacts.i[k], m.contacts.j[k]);
      EXPECT_EQ(m.contacts.kind[k], m.is_joint_pair(m.contacts.i[k], m.contacts.j[k])
                                        ? ContactKind::joint
                                        : ContactKind::regular);
    }
  std::vector<std::pair<std::int32_t, std::int32_t>> found;
  for (const TouchingPair& t : touching_pairs(m)) found.emplace_back(t.i, t.j);
  EXPECT_EQ(found, listed);
  std::size_t wall_touching = 0;
  for (double f : m.wall_contacts.fn) wall_touching += (f > 0.0);
  EXPECT_EQ(wall_touching, touching_walls(m).size());
}

TEST(ContactCounting, IndependentOfAStaleContactList) {
  // Move P5 into P0 without rebuilding: the list does not hold the pair (skin 0), the count
  // still sees the overlap (the broken bond b4 does not hide it).
  Model m = hand_built_model();
  m.skin = 0.0;
  m.rebuild_contacts();
  m.particles.x[5] = -1.75;
  EXPECT_EQ(contact_counts(m, CountRule::touching_only()), (Counts{2, 1, 1, 1, 0, 1, 0, 0}));
  // Breaking the intact bond b0 makes the (zero-overlap) pair neither a bond nor touching.
  m.bonds.state[0] = BondState::broken_tension;
  EXPECT_EQ(contact_counts(m), (Counts{2, 1, 1, 1, 0, 1, 0, 0}));
}

TEST(ContactCounting, EmptyAndSingleParticleModels) {
  Model empty;
  EXPECT_TRUE(contact_counts(empty).empty());
  EXPECT_TRUE(touching_pairs(empty).empty());
  Model one;
  one.particles.add(0, 0, 1, 1000, 1);
  EXPECT_EQ(contact_counts(one, CountRule{true, true, true, true}), Counts{0});
}

TEST(ContactCounting, RuleNames) {
  EXPECT_EQ(CountRule{}, CountRule::paper());
  for (const std::string& name : count_rule_names()) {
    const auto rule = count_rule_from_name(name);
    ASSERT_TRUE(rule.has_value()) << name;
    EXPECT_EQ(to_string(*rule), name);
  }
  EXPECT_EQ(to_string(CountRule::with_joints()), "with-joints");
  EXPECT_EQ(to_string(CountRule{true, false, true, true}), "bonds+joints+walls");
  EXPECT_EQ(to_string(CountRule{false, false, false, false}), "none");
  EXPECT_FALSE(count_rule_from_name("everything").has_value());
}

// ---- brute force --------------------------------------------------------------------------

struct BruteForce {
  const Model& m;
  std::set<std::uint64_t> joints;
  std::vector<std::vector<int>> intact;  // intact bonds between each pair

  explicit BruteForce(const Model& model) : m(model) {
    const std::size_t n = m.particles.size();
    intact.assign(n, std::vector<int>(n, 0));
    for (std::size_t k = 0; k < m.bonds.size(); ++k)
      if (m.bonds.state[k] == BondState::intact) {
        ++intact[m.bonds.i[k]][m.bonds.j[k]];
        ++intact[m.bonds.j[k]][m.bonds.i[k]];
      }
    for (std::uint64_t key : m.joints.keys()) joints.insert(key);
  }

  Counts count(const CountRule& rule) const {
    const auto& P = m.particles;
    const std::size_t n = P.size();
    Counts c(n, 0);
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) {
        if (a == b) continue;
        if (rule.intact_bonds) c[a] += intact[a][b];
        if (intact[a][b] > 0) continue;
        const std::size_t lo = std::min(a, b), hi = std::max(a, b);
        const double dx = P.x[hi] - P.x[lo], dy = P.y[hi] - P.y[lo];
        const double rs = P.radius[a] + P.radius[b];
        const bool touching = dx * dx + dy * dy < rs * rs && rs - std::sqrt(dx * dx + dy * dy) > 0;
        if (!touching) continue;
        const bool joint = joints.count((static_cast<std::uint64_t>(lo) << 32) | hi) > 0;
        if (joint ? rule.joint_contacts : rule.touching_contacts) ++c[a];
      }
      if (rule.walls)
        for (const Wall& w : m.walls) {
          // Distance from the centre to the segment, by projection.
          const double ex = w.p2.x - w.p1.x, ey = w.p2.y - w.p1.y;
          const double qx = P.x[a] - w.p1.x, qy = P.y[a] - w.p1.y;
          const double t = std::clamp((qx * ex + qy * ey) / (ex * ex + ey * ey), 0.0, 1.0);
          const double d = std::hypot(qx - t * ex, qy - t * ey);
          if (P.radius[a] - d > 0.0) ++c[a];
        }
    }
    return c;
  }
};

TEST(ContactCounting, RandomConfigurationMatchesBruteForce) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> pos(0.0, 10.0), rad(0.15, 0.35), u(0.0, 1.0);
  Model m;
  const int n = 500;
  for (int p = 0; p < n; ++p) m.particles.add(pos(rng), pos(rng), rad(rng), 2650, 1);
  const auto& P = m.particles;
  const BondState states[] = {BondState::intact, BondState::broken_tension, BondState::broken_shear,
                              BondState::removed};
  std::vector<std::uint64_t> joint_keys;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double d = std::hypot(P.x[b] - P.x[a], P.y[b] - P.y[a]);
      if (d > P.radius[a] + P.radius[b] + 0.1) continue;
      const double roll = u(rng);
      if (roll < 0.5) {
        const BondState s = states[static_cast<int>(u(rng) * 4) % 4];
        add_bond(m, a, b, s);
        if (s == BondState::removed) joint_keys.push_back(Model::pair_key(a, b));
      } else if (roll < 0.65) {
        joint_keys.push_back(Model::pair_key(a, b));  // a joint pair without a bond
      }
    }
  // A duplicate intact bond counts twice as a bond, like any other bond.
  add_bond(m, m.bonds.i[0], m.bonds.j[0], BondState::intact);
  m.joints.add(std::move(joint_keys));
  m.bonds.build_incidence(P.size());
  for (int w = 0; w < 3; ++w) {
    Wall wall;
    wall.p1 = {pos(rng), pos(rng)};
    wall.p2 = {pos(rng), pos(rng)};
    m.walls.push_back(wall);
  }
  m.skin = 0.05;
  m.rebuild_contacts();

  const BruteForce brute(m);
  std::size_t touching_total = 0;
  for (int bits = 0; bits < 16; ++bits) {
    const CountRule rule{(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0};
    const Counts expected = brute.count(rule);
    EXPECT_EQ(contact_counts(m, rule), expected) << "rule " << to_string(rule);
    if (bits == 2)
      for (int c : expected) touching_total += static_cast<std::size_t>(c);
  }
  // The configuration exercises every kind of interaction.
  EXPECT_GT(touching_total, 100u);
  EXPECT_GT(m.bonds.intact_count(), 100u);
  EXPECT_GT(m.joints.size(), 100u);
  std::size_t joint_touching = 0;
  for (const TouchingPair& t : touching_pairs(m)) joint_touching += (t.kind == ContactKind::joint);
  EXPECT_GT(joint_touching, 10u);
  EXPECT_GT(touching_walls(m).size(), 5u);
}

}  // namespace
}  // namespace demdfn
