// Coupling against an independent brute-force oracle: every link (intact bond or touching
// unbonded pair, enumerated over all pairs) is tested against every fracture segment with an
// exact integer (__int128) predicate. Coordinates are integers, so both sides must agree
// exactly, degenerate cases included (fractures through disk centres, along lattice rows,
// tips on links).
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "coupling/fracture_coupling.hpp"
#include "dfn_test_support.hpp"

namespace demdfn {
namespace {

using test::Disk;
using test::ISeg;

struct Expected {
  std::set<std::size_t> removed_bonds;
  std::set<std::uint64_t> joint_keys;
  std::set<std::int32_t> joint_particles;
  std::vector<std::size_t> removed_per_fracture, contacts_per_fracture;
  std::vector<std::set<std::int32_t>> particles_per_fracture;
};

std::int64_t as_int(double v) {
  return static_cast<std::int64_t>(v);
}

Expected oracle(const Model& m, const FractureSet& f, double touch_tolerance) {
  const ParticleStore& ps = m.particles;
  const std::size_t n = ps.size();
  Expected e;
  e.removed_per_fracture.assign(f.size(), 0);
  e.contacts_per_fracture.assign(f.size(), 0);
  e.particles_per_fracture.resize(f.size());
  std::set<std::uint64_t> intact;
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.state[k] == BondState::intact)
      intact.insert(Model::pair_key(m.bonds.i[k], m.bonds.j[k]));
  struct L {
    std::int32_t a, b;
    long bond;
  };
  std::vector<L> links;
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.state[k] == BondState::intact)
      links.push_back({m.bonds.i[k], m.bonds.j[k], static_cast<long>(k)});
  double rsum = 0.0;
  for (double r : ps.radius) rsum += r;
  const double extra = touch_tolerance * (rsum / static_cast<double>(n));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const double dx = ps.x[b] - ps.x[a], dy = ps.y[b] - ps.y[a];
      const double cut = ps.radius[a] + ps.radius[b] + extra;
      if (dx * dx + dy * dy >= cut * cut) continue;
      const auto ia = static_cast<std::int32_t>(a), ib = static_cast<std::int32_t>(b);
      if (!intact.count(Model::pair_key(ia, ib))) links.push_back({ia, ib, -1});
    }
  for (const L& l : links) {
    const ISeg link{as_int(ps.x[l.a]), as_int(ps.y[l.a]), as_int(ps.x[l.b]), as_int(ps.y[l.b])};
    for (std::size_t fi = 0; fi < f.size(); ++fi) {
      const auto& p = f.fractures[fi].points;
      bool hit = false;
      for (std::size_t s = 0; s + 1 < p.size() && !hit; ++s)
        hit = test::intersect_i(
            link, {as_int(p[s].x), as_int(p[s].y), as_int(p[s + 1].x), as_int(p[s + 1].y)});
      if (!hit) continue;
      if (l.bond >= 0) {
        e.removed_bonds.insert(static_cast<std::size_t>(l.bond));
        ++e.removed_per_fracture[fi];
      } else {
        ++e.contacts_per_fracture[fi];
      }
      e.joint_keys.insert(Model::pair_key(l.a, l.b));
      e.joint_particles.insert(l.a);
      e.joint_particles.insert(l.b);
      e.particles_per_fracture[fi].insert(l.a);
      e.particles_per_fracture[fi].insert(l.b);
    }
  }
  return e;
}

// Random integer fractures over the particle box, with deliberately degenerate ones: through
// disk centres, along a row of centres, and with tips on centres.
FractureSet random_fractures(const std::vector<Disk>& disks, std::uint64_t seed, int count) {
  Rng rng(seed);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Disk& d : disks) {
    x0 = std::min(x0, d.x);
    y0 = std::min(y0, d.y);
    x1 = std::max(x1, d.x);
    y1 = std::max(y1, d.y);
  }
  auto ri = [&](double lo, double hi) { return std::floor(rng.uniform(lo, hi)); };
  auto centre = [&]() {
    const Disk& d =
        disks[static_cast<std::size_t>(rng.uniform() * static_cast<double>(disks.size()))];
    return Vec2{d.x, d.y};
  };
  FractureSet set;
  for (int k = 0; k < count; ++k) {
    Fracture f;
    f.id = 1000 + k;
    const int kind = k % 5;
    if (kind == 0) {  // straight, random
      f.points = {Vec2{ri(x0 - 2000, x1 + 2000), ri(y0, y1)}, Vec2{ri(x0, x1), ri(y0, y1)}};
    } else if (kind == 1) {  // polyline
      Vec2 p{ri(x0, x1), ri(y0, y1)};
      f.points.push_back(p);
      for (int s = 0; s < 3; ++s) {
        p = p + Vec2{ri(-8000, 8000), ri(-8000, 8000)};
        f.points.push_back(p);
      }
    } else if (kind == 2) {  // between two disk centres: passes through centres
      const Vec2 a = centre(), b = centre();
      f.points = {a, b};
      if (a.x == b.x && a.y == b.y) f.points[1] = a + Vec2{3000, 0};
    } else if (kind == 3) {  // along the row of a centre
      const Vec2 a = centre();
      f.points = {a + Vec2{-ri(0, 6000), 0}, a + Vec2{ri(1, 6000), 0}};
    } else {  // tip on a centre, random direction
      const Vec2 a = centre();
      f.points = {a, a + Vec2{ri(-9000, 9000), ri(-9000, 9000) + 1}};
    }
    set.fractures.push_back(f);
  }
  return set;
}

void break_some_bonds(Model& m, std::uint64_t seed) {
  Rng rng(seed);
  for (auto& s : m.bonds.state)
    if (rng.uniform() < 0.05) s = BondState::broken_tension;
}

void check_against_oracle(const std::vector<Disk>& disks, double bond_gap, double touch,
                          std::uint64_t seed) {
  Model m = test::make_model(disks, bond_gap);
  break_some_bonds(m, seed);
  const FractureSet f = random_fractures(disks, seed, 40);
  const Expected e = oracle(m, f, touch);
  CouplingOptions opt;
  opt.crossing_tolerance = 0.0;  // exact: the integer oracle has no tolerance
  opt.touch_tolerance = touch;
  const CouplingReport r = couple_fractures(m, f, opt);

  std::set<std::size_t> removed;
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.state[k] == BondState::removed) removed.insert(k);
  EXPECT_EQ(removed, e.removed_bonds);
  EXPECT_EQ(r.removed_links, e.removed_bonds.size());
  EXPECT_EQ(std::set<std::uint64_t>(m.joints.keys().begin(), m.joints.keys().end()), e.joint_keys);
  EXPECT_EQ(m.joints.size(), e.joint_keys.size());
  EXPECT_EQ(std::set<std::int32_t>(r.joint_particles.begin(), r.joint_particles.end()),
            e.joint_particles);
  std::set<std::int32_t> typed;
  for (std::size_t p = 0; p < m.particles.size(); ++p)
    if (m.particles.type[p] == ParticleType::joint) typed.insert(static_cast<std::int32_t>(p));
  EXPECT_EQ(typed, e.joint_particles);
  ASSERT_EQ(r.fractures.size(), f.size());
  for (std::size_t fi = 0; fi < f.size(); ++fi) {
    EXPECT_EQ(r.fractures[fi].removed_links, e.removed_per_fracture[fi]) << "fracture " << fi;
    EXPECT_EQ(r.fractures[fi].joint_contacts, e.contacts_per_fracture[fi]) << "fracture " << fi;
    EXPECT_EQ(r.fractures[fi].joint_particles, e.particles_per_fracture[fi].size()) << fi;
    std::set<std::int32_t> got;
    for (const JointPair* p = r.pairs_begin(fi); p != r.pairs_end(fi); ++p) {
      EXPECT_EQ(p->fracture, fi);
      got.insert(p->i);
      got.insert(p->j);
    }
    EXPECT_EQ(got, e.particles_per_fracture[fi]) << "fracture " << fi;
  }
  // The case must not be trivial: both passes find crossings.
  EXPECT_GT(e.removed_bonds.size(), 50u);
  std::size_t contacts = 0;
  for (std::size_t c : e.contacts_per_fracture) contacts += c;
  EXPECT_GT(contacts, 5u);
  EXPECT_GT(r.contacts_tested, 0u);
}

TEST(CouplingOracle, HexagonalLattice) {
  // Spacing 1000, rows 866 apart (integer coordinates): six bonded neighbours per disk.
  const auto disks = test::hex_disks(36, 40, 1000, 866, 500);
  for (std::uint64_t seed : {1, 2, 3}) check_against_oracle(disks, 1.0, 1e-3, seed);
}

TEST(CouplingOracle, SquareLattice) {
  const auto disks = test::square_disks(36, 36, 1000, 500);
  for (std::uint64_t seed : {4, 5, 6}) check_against_oracle(disks, 1.0, 1e-3, seed);
}

TEST(CouplingOracle, PolydisperseDisksPlacedByHand) {
  // Radii 380..520 on a jittered grid: overlapping pairs are bonded, pairs with a gap below
  // 0.1 mean radius are touching unbonded pairs tested by the contact pass.
  for (std::uint64_t seed : {7, 8, 9}) {
    const auto disks = test::polydisperse_disks(36, 36, 1000, 380, 520, 60, seed);
    check_against_oracle(disks, 0.0, 0.1, seed);
  }
}

}  // namespace
}  // namespace demdfn
