// Packings, interior coordination of intact lattices, and cell-grid contact detection
// against a brute-force O(N^2) search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/cell_grid.hpp"
#include "core/rng.hpp"
#include "model_fixtures.hpp"
#include "particles/packing.hpp"
#include "solver/relaxed_packing.hpp"

namespace demdfn {
namespace {

std::vector<int> intact_bond_counts(const Model& m) {
  std::vector<int> counts(m.particles.size(), 0);
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.state[k] == BondState::intact) ++counts[m.bonds.i[k]], ++counts[m.bonds.j[k]];
  return counts;
}

void expect_interior_coordination(PackingParams::Kind kind, int expected) {
  const double r = 0.5e-3, w = 0.02, h = 0.015;
  Model m = build_model(testing::lattice_config(kind, w, h, r));
  const auto counts = intact_bond_counts(m);
  std::size_t interior = 0;
  for (std::size_t p = 0; p < m.particles.size(); ++p) {
    const double x = m.particles.x[p], y = m.particles.y[p];
    if (x < 3 * r || x > w - 3 * r || y < 3 * r || y > h - 3 * r) continue;
    ++interior;
    EXPECT_EQ(counts[p], expected) << "particle " << p << " at " << x << ", " << y;
  }
  EXPECT_GT(interior, 100u);
}

TEST(Coordination, IntactHexagonalInteriorIsSix) {
  expect_interior_coordination(PackingParams::Kind::hexagonal, 6);
}
TEST(Coordination, IntactSquareInteriorIsFour) {
  expect_interior_coordination(PackingParams::Kind::square, 4);
}

TEST(Packing, HexagonalRectangleCountAndContainment) {
  SampleParams s;
  s.width = 0.1;
  s.height = 0.1;
  const Packing p = hexagonal_packing(s, 0.5e-3);
  // 100 disks per even row, 99 per odd row, floor((0.1 - 1e-3) / (sqrt(3) 0.5e-3)) + 1 rows.
  const long rows = static_cast<long>(std::floor((0.1 - 1e-3) / (std::sqrt(3.0) * 0.5e-3))) + 1;
  const long expected = (rows / 2 + rows % 2) * 100 + (rows / 2) * 99;
  EXPECT_EQ(static_cast<long>(p.size()), expected);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_GE(p.x[k], p.r[k] - 1e-12);
    EXPECT_LE(p.x[k], 0.1 - p.r[k] + 1e-12);
    EXPECT_GE(p.y[k], p.r[k] - 1e-12);
    EXPECT_LE(p.y[k], 0.1 - p.r[k] + 1e-12);
  }
}

TEST(Packing, DiscSamplesLieInsideTheDisc) {
  SampleParams s;
  s.shape = SampleParams::Shape::disc;
  s.diameter = 0.05;
  for (const Packing& p : {hexagonal_packing(s, 0.5e-3), square_packing(s, 0.5e-3)}) {
    ASSERT_GT(p.size(), 500u);
    for (std::size_t k = 0; k < p.size(); ++k)
      EXPECT_LE(std::hypot(p.x[k] - 0.025, p.y[k] - 0.025), 0.025 - p.r[k] + 1e-12);
  }
}

TEST(Packing, PolydisperseIsDenseReproducibleAndWithinRadiusBounds) {
  SampleParams s;
  s.width = 0.02;
  s.height = 0.02;
  const double mean = 0.4e-3, ratio = 1.66;
  const Packing a = polydisperse_packing(s, mean, ratio, 42);
  const Packing b = polydisperse_packing(s, mean, ratio, 42);
  const Packing c = polydisperse_packing(s, mean, ratio, 43);
  ASSERT_EQ(a.x, b.x);
  ASSERT_EQ(a.r, b.r);
  EXPECT_NE(a.x, c.x);
  const double r_min = 2 * mean / (1 + ratio), r_max = ratio * r_min;
  double solid = 0.0, max_overlap = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_GE(a.r[k], r_min);
    EXPECT_LE(a.r[k], r_max);
    solid += M_PI * a.r[k] * a.r[k];
    for (std::size_t l = k + 1; l < a.size(); ++l) {
      const double d = std::hypot(a.x[l] - a.x[k], a.y[l] - a.y[k]);
      max_overlap = std::max(max_overlap, (a.r[k] + a.r[l] - d) / std::min(a.r[k], a.r[l]));
    }
  }
  EXPECT_GT(solid / (0.02 * 0.02), 0.78);  // dense: porosity below 0.22
  EXPECT_LT(max_overlap, 0.1);             // relaxed: overlaps below a tenth of the smaller radius
  // Bonded, most disks have at least 3 neighbours (a connected skeleton).
  Config cfg = testing::lattice_config(PackingParams::Kind::polydisperse, 0.02, 0.02, mean);
  cfg.packing.seed = 42;
  cfg.packing.bond_gap_tolerance = 0.02;
  Model m = build_model(cfg);
  const auto counts = intact_bond_counts(m);
  const auto well_connected =
      std::count_if(counts.begin(), counts.end(), [](int n) { return n >= 3; });
  EXPECT_GT(static_cast<double>(well_connected) / static_cast<double>(counts.size()), 0.8);
}

TEST(CellGrid, PairsEqualBruteForceOnRandomPolydisperseSet) {
  Rng rng(11);
  std::vector<double> x, y, r;
  for (int k = 0; k < 1500; ++k) {
    x.push_back(rng.uniform(0, 0.05));
    y.push_back(rng.uniform(0, 0.03));
    r.push_back(rng.uniform(0.3e-3, 0.5e-3));
  }
  const double skin = 0.1e-3;
  CellGrid grid;
  grid.build(x, y, 2 * 0.5e-3 + skin);
  std::vector<std::pair<std::size_t, std::size_t>> found, brute;
  grid.for_each_pair(
      x, y, [&](std::size_t a, std::size_t b) { return r[a] + r[b] + skin; },
      [&](std::size_t a, std::size_t b) { found.emplace_back(a, b); });
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = a + 1; b < x.size(); ++b)
      if (std::hypot(x[b] - x[a], y[b] - y[a]) < r[a] + r[b] + skin) brute.emplace_back(a, b);
  EXPECT_EQ(found, brute);  // same pairs, same order
  EXPECT_GT(brute.size(), 500u);
}

TEST(ContactList, UnbondedCandidatesEqualBruteForceAfterRebuild) {
  Config cfg = testing::lattice_config(PackingParams::Kind::polydisperse, 0.015, 0.015, 0.4e-3);
  cfg.packing.bond_gap_tolerance = 0.0;  // bond only overlapping pairs
  Model m = build_model(cfg);
  // Break a third of the bonds by hand: those pairs must come back as contact candidates.
  for (std::size_t k = 0; k < m.bonds.size(); k += 3) m.bonds.state[k] = BondState::broken_tension;
  m.rebuild_contacts();
  const std::vector<std::pair<int, int>> listed = testing::listed_contacts(m);
  EXPECT_EQ(listed, testing::unbonded_candidates(m));
  EXPECT_GT(listed.size(), m.bonds.size() / 4);
}

}  // namespace
}  // namespace demdfn
