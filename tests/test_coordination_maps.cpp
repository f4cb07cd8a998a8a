// Coordination maps on generated packings: intact hexagonal (6) and square (4) samples, a
// single straight crack in a hexagonal sample (low windows along the crack only, extracted
// length within one window spacing), the per-particle counts against a recount from
// bonds.csv and the DFN, and the CSV / PNG / VTI outputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/segment_geometry.hpp"
#include "inversion/window_sweep.hpp"
#include "measure/coordination_map.hpp"
#include "model_fixtures.hpp"
#include "output/map_outputs.hpp"
#include "output/state_tables.hpp"

namespace demdfn {
namespace {

constexpr double kR = 0.5e-3;

Model lattice(PackingParams::Kind kind, double w, double h) {
  return build_model(testing::lattice_config(kind, w, h, kR));
}

// Interior windows: a margin of one particle diameter keeps the outermost row (fewer
// contacts) out of every unflagged window.
CoordinationMap interior_map(const Model& m, double w, double h, double ratio) {
  const double rw = window_radius_from_ratio(ratio, m.mean_radius());
  return measure_map(m, grid_layout(Domain::rectangle(0, 0, w, h), {rw, 0.0, 2.0 * kR}));
}

TEST(CoordinationMap, IntactHexagonalReadsSix) {
  const Model m = lattice(PackingParams::Kind::hexagonal, 0.02, 0.02);
  for (double ratio : {0.5, 1.0, 1.6}) {
    const CoordinationMap map = interior_map(m, 0.02, 0.02, ratio);
    std::size_t interior = 0;
    for (std::size_t k = 0; k < map.windows.size(); ++k) {
      if (map.flags[k]) continue;
      ++interior;
      EXPECT_DOUBLE_EQ(map.windows[k].value, 6.0) << ratio << " window " << k;
    }
    EXPECT_GT(interior, 4u) << ratio;
  }
}

TEST(CoordinationMap, IntactSquareReadsFour) {
  const Model m = lattice(PackingParams::Kind::square, 0.02, 0.02);
  const CoordinationMap map = interior_map(m, 0.02, 0.02, 1.0);
  std::size_t interior = 0;
  for (std::size_t k = 0; k < map.windows.size(); ++k)
    if (!map.flags[k]) {
      ++interior;
      EXPECT_DOUBLE_EQ(map.windows[k].value, 4.0) << k;
    }
  EXPECT_GT(interior, 10u);
}

struct CrackedSample {
  Model model;
  FractureSet truth;
  Domain sample = Domain::rectangle(0, 0, 0.04, 0.03);
};

CrackedSample single_crack(double length, double dip_deg) {
  CrackedSample s;
  s.model = lattice(PackingParams::Kind::hexagonal, 0.04, 0.03);
  s.truth.fractures.push_back(make_segment_fracture({0.0201, 0.01513}, length, dip_deg, 1));
  couple_fractures(s.model, s.truth);
  return s;
}

TEST(CoordinationMap, SingleCrackLowWindowsLieAlongTheCrack) {
  const CrackedSample s = single_crack(0.02, 0.0);
  const Fracture& f = s.truth.fractures[0];
  for (double ratio : {0.5, 0.8, 1.2}) {
    const double rw = window_radius_from_ratio(ratio, kR);
    const CoordinationMap map = measure_map(s.model, grid_layout(s.sample, {rw, 0.0, 2.0 * kR}));
    const MapInversion inv = invert_map(map, s.truth);
    ASSERT_GT(inv.binary.cracked_count, 0u) << ratio;
    EXPECT_DOUBLE_EQ(inv.binary.matrix_value, 6.0);
    for (std::size_t k = 0; k < map.windows.size(); ++k) {
      if (!inv.binary.cracked[k]) continue;
      // A member's removed link reaches at most 2R beyond the window.
      const double d = point_segment_distance(map.layout.centre(k), f.points[0], f.points[1]);
      EXPECT_LE(d, rw + 2.0 * kR) << ratio << " window " << k;
    }
    // Away from the crack, every usable window is intact.
    const auto usable = map.usable();
    for (std::size_t k = 0; k < map.windows.size(); ++k) {
      const double d = point_segment_distance(map.layout.centre(k), f.points[0], f.points[1]);
      if (usable[k] && d > rw + 2.0 * kR) {
        EXPECT_DOUBLE_EQ(map.windows[k].value, 6.0);
      }
    }
    const InversionResult& r = inv.result;
    ASSERT_EQ(r.cracks.size(), 1u) << ratio;
    EXPECT_TRUE(r.false_positives.empty());
    ASSERT_EQ(r.fractures[0].status, MatchStatus::matched);
    if (ratio <= 0.8) {
      EXPECT_LE(std::abs(r.cracks[0].length - 0.02), map.layout.spacing) << ratio;
      EXPECT_NEAR(r.cracks[0].angle_deg, 0.0, 5.0);
    }
  }
}

TEST(CoordinationMap, CountsMatchRecountFromBondsCsvAndDfn) {
  CrackedSample s = single_crack(0.015, 30.0);
  const auto dir = testing::test_dir("coordination_recount");
  write_bonds_csv(dir / "bonds.csv", s.model);
  // Recount: read (i, j) of every bond back, decide from the DFN geometry alone whether it is
  // cut (its centre-to-centre segment meets the fracture), count the uncut ones per disk.
  std::ifstream in(dir / "bonds.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::int32_t> recount(s.model.particles.size(), 0);
  const Fracture& f = s.truth.fractures[0];
  std::size_t cut = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string id, i, j;
    std::getline(ss, id, ',');
    std::getline(ss, i, ',');
    std::getline(ss, j, ',');
    const int a = std::stoi(i), b = std::stoi(j);
    const Vec2 pa{s.model.particles.x[a], s.model.particles.y[a]};
    const Vec2 pb{s.model.particles.x[b], s.model.particles.y[b]};
    if (segments_intersect(pa, pb, f.points[0], f.points[1])) {
      ++cut;
      continue;
    }
    ++recount[a];
    ++recount[b];
  }
  EXPECT_GT(cut, 10u);
  EXPECT_EQ(contact_counts(s.model, CountRule::paper()), recount);
  // A window's value is the mean recount over its members.
  const WindowMeasurer w(s.model);
  const WindowCircle c{{0.0201, 0.01513}, 1.3e-3};
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < s.model.particles.size(); ++k)
    if (std::hypot(s.model.particles.x[k] - c.centre.x, s.model.particles.y[k] - c.centre.y) <=
        c.radius) {
      sum += recount[k];
      ++n;
    }
  const WindowMeasurement m = w.measure(c);
  EXPECT_EQ(m.members(), n);
  EXPECT_DOUBLE_EQ(m.value, sum / static_cast<double>(n));
  EXPECT_LT(m.value, 6.0);
}

TEST(CoordinationMap, WritesCsvPngAndVti) {
  const CrackedSample s = single_crack(0.02, 0.0);
  const auto dir = testing::test_dir("coordination_map_outputs");
  const WindowLayout layout = grid_layout(s.sample, {1e-3, 0.0, 0.0});
  const CoordinationMap map = measure_map(s.model, layout);
  const auto mauldon = mauldon_on_windows(s.truth, layout, s.sample);
  write_map_csv(dir / "map.csv", map, &mauldon);
  write_map_png(dir / "map.png", map, &s.truth);
  write_map_vti(dir / "map.vti", map);
  const std::string csv = testing::read_file(dir / "map.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "x,y,value,members,flag,porosity,sxx,sxy,syy,mauldon_n,mauldon_m,p21,p20,"
            "mauldon_mean_length");
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), layout.size() + 1);
  EXPECT_GT(std::filesystem::file_size(dir / "map.png"), 1000u);
  EXPECT_NE(testing::read_file(dir / "map.vti").find("Name=\"coordination\""), std::string::npos);
  // Mauldon: windows crossed by the crack see intersections; the total P21 is positive.
  std::size_t crossed = 0;
  for (const auto& e : mauldon) crossed += e.intersections > 0;
  EXPECT_GT(crossed, 0u);
}

}  // namespace
}  // namespace demdfn
