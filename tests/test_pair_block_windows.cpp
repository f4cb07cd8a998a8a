// The bond loop's table of block windows (solver/kernels/pair_block_windows.hpp) against a
// brute-force reading: every entry reads back each lane's end, its windows lie in the disk
// arrays, a side has one window where one holds its ends, and a side is left to a gather
// only where no two windows hold its ends. And the model builds the table again when its
// bonds' ends change (a load, ends changed in place), so a step never reads the ends of bonds
// it no longer has.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "io/binary_stream.hpp"
#include "model_fixtures.hpp"
#include "solver/kernels/pair_block_windows.hpp"

namespace demdfn {
namespace {

// The fewest windows of `lanes` consecutive disks (inside [0, disks)) that hold the ends,
// tried over every choice of starts (a window can start at an end, or be kept inside the
// arrays): 1, 2, or 0 where two do not.
int fewest_windows(const std::int32_t* ends, int lanes, std::int32_t disks) {
  std::vector<std::int32_t> starts;
  for (int l = 0; l < lanes; ++l) starts.push_back(std::min(ends[l], disks - lanes));
  auto holds = [&](std::int32_t s, std::int32_t e) { return e >= s && e < s + lanes; };
  for (const std::int32_t s : starts)
    if (std::all_of(ends, ends + lanes, [&](std::int32_t e) { return holds(s, e); })) return 1;
  for (const std::int32_t s : starts)
    for (const std::int32_t t : starts)
      if (std::all_of(ends, ends + lanes,
                      [&](std::int32_t e) { return holds(s, e) || holds(t, e); }))
        return 2;
  return 0;
}

// Checks one side of an entry against its ends; returns its number of windows.
int expect_side_reads_back(const std::int32_t* ends, int lanes, std::int32_t disks,
                           std::int32_t first, std::int32_t second, const std::uint8_t* index,
                           int windows) {
  const int per_lane = 8 / lanes;
  EXPECT_GE(first, 0);
  EXPECT_LE(first, disks - lanes);
  EXPECT_GE(second, 0);
  EXPECT_LE(second, disks - lanes);
  for (int l = 0; l < lanes; ++l) {
    const int slot = index[l * per_lane] / per_lane;
    for (int h = 0; h < per_lane; ++h) EXPECT_EQ(index[l * per_lane + h], slot * per_lane + h);
    EXPECT_LT(slot, windows * lanes) << "lane " << l;
    const std::int32_t start = slot < lanes ? first : second;
    EXPECT_EQ(start + slot % lanes, ends[l]) << "lane " << l;
  }
  return windows;
}

// Every entry of the table of (i, j) for `lanes` lanes; returns the number of blocks with a
// side read with a gather.
std::size_t expect_table_reads_back(const std::vector<std::int32_t>& i,
                                    const std::vector<std::int32_t>& j, std::int32_t disks,
                                    int lanes) {
  const PairBlockTable t = pair_block_table(i.data(), j.data(), i.size(), disks, lanes);
  EXPECT_EQ(t.lanes, lanes);
  EXPECT_EQ(t.disks, disks);
  EXPECT_EQ(t.blocks.size(), i.size() / static_cast<std::size_t>(lanes));
  std::size_t gathered = 0;
  for (std::size_t b = 0; b < t.blocks.size(); ++b) {
    SCOPED_TRACE(::testing::Message() << lanes << " lanes, block " << b);
    const PairBlockWindows& e = t.blocks[b];
    const std::int32_t* bi = i.data() + b * lanes;
    const std::int32_t* bj = j.data() + b * lanes;
    EXPECT_LE(e.kind, block_kind(2, 2));
    const int i_windows = e.kind % 3, j_windows = e.kind / 3;
    EXPECT_EQ(i_windows, fewest_windows(bi, lanes, disks));
    EXPECT_EQ(j_windows, fewest_windows(bj, lanes, disks));
    if (i_windows > 0)
      expect_side_reads_back(bi, lanes, disks, e.i_first, e.i_second, e.i_index, i_windows);
    if (j_windows > 0)
      expect_side_reads_back(bj, lanes, disks, e.j_first, e.j_second, e.j_index, j_windows);
    gathered += i_windows == 0 || j_windows == 0;
  }
  return gathered;
}

TEST(PairBlockWindows, HandPickedBlocks) {
  // Blocks of 4: one window (in any lane order), two, none, and windows kept inside the
  // last disks; the pairs beyond the last whole block have no entry.
  const std::vector<std::int32_t> i = {10, 11, 12, 13, 13, 10, 12, 11, 10, 40, 11,
                                       41, 5,  30, 60, 90, 98, 99, 97, 99, 1,  2};
  const std::vector<std::int32_t> j = {20, 21, 50, 51, 14, 15, 16, 17, 12, 13, 44,
                                       42, 6,  7,  8,  9,  0,  1,  99, 98, 3,  4};
  EXPECT_EQ(expect_table_reads_back(i, j, 100, 4), 1u);
  const PairBlockTable t = pair_block_table(i.data(), j.data(), i.size(), 100, 4);
  EXPECT_EQ(t.blocks[0].kind, block_kind(1, 2));
  EXPECT_EQ(t.blocks[1].kind, block_kind(1, 1));
  EXPECT_EQ(t.blocks[2].kind, block_kind(2, 2));
  EXPECT_EQ(t.blocks[3].kind, block_kind(0, 1));  // i spans 4 windows
  EXPECT_EQ(t.blocks[4].kind, block_kind(1, 2));
  EXPECT_EQ(t.blocks[4].i_first, 96);                    // from 97, kept inside the 100 disks
  EXPECT_EQ(expect_table_reads_back(i, j, 100, 8), 1u);  // the second block: i spans 6
  EXPECT_THROW(pair_block_table(i.data(), j.data(), i.size(), 3, 4), Error);
  EXPECT_THROW(pair_block_table(i.data(), j.data(), i.size(), 100, 6), Error);
}

TEST(PairBlockWindows, PackingsAndShuffledBonds) {
  for (const auto kind : {PackingParams::Kind::hexagonal, PackingParams::Kind::square,
                          PackingParams::Kind::polydisperse}) {
    const Model m = build_model(testing::lattice_config(kind, 0.012, 0.01, 0.2e-3));
    std::vector<std::int32_t> i(m.bonds.i.begin(), m.bonds.i.end());
    std::vector<std::int32_t> j(m.bonds.j.begin(), m.bonds.j.end());
    const auto disks = static_cast<std::int32_t>(m.particles.size());
    ASSERT_GT(i.size(), 1000u);
    for (const int lanes : {4, 8}) {
      // In a lattice nearly every block's ends lie in windows; a polydisperse packing numbers
      // its disks in no spatial order, so there most blocks gather their j ends.
      const std::size_t gathered = expect_table_reads_back(i, j, disks, lanes);
      if (kind != PackingParams::Kind::polydisperse) {
        EXPECT_LT(gathered, i.size() / 100);
      }
    }
    std::mt19937_64 rng(7);
    for (std::size_t k = i.size(); k > 1; --k) {
      const std::size_t o = rng() % k;
      std::swap(i[k - 1], i[o]);
      std::swap(j[k - 1], j[o]);
    }
    for (const int lanes : {4, 8}) {
      // Shuffled, most blocks are left to gathers.
      EXPECT_GT(expect_table_reads_back(i, j, disks, lanes), i.size() / lanes / 2);
    }
  }
}

TEST(PairBlockWindows, ALoadedModelStepsWithItsOwnBonds) {
  // A model whose table has been built (a step) loads the state of one with the same disks
  // and as many bonds joining other pairs: its next steps must be those of the loaded model.
  const Model built =
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, 0.012, 0.01, 0.25e-3));
  Model other = built;
  std::mt19937_64 rng(11);
  for (std::size_t k = other.bonds.size(); k > 1; --k) {
    const std::size_t o = rng() % k;
    std::swap(other.bonds.i[k - 1], other.bonds.i[o]);
    std::swap(other.bonds.j[k - 1], other.bonds.j[o]);
  }
  for (std::size_t p = 0; p < other.particles.size(); ++p)
    other.particles.vx[p] = 1e-3 * static_cast<double>(p % 7);
  other.bonds.build_incidence(other.particles.size());
  Model m = built;
  m.step();
  BinaryWriter w;
  other.save(w);
  BinaryReader r(w.bytes().data(), w.bytes().size());
  m.load(r);
  for (int s = 0; s < 3; ++s) {
    m.step();
    other.step();
  }
  EXPECT_EQ(m.state_hash(), other.state_hash());
}

TEST(PairBlockWindows, BondsWithNewEndsStepWithThem) {
  // Bonds whose ends are changed in place, then the particles' bond table rebuilt (as
  // BondStore asks), step as a model built with those ends does.
  Model m =
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, 0.012, 0.01, 0.25e-3));
  m.step();
  std::mt19937_64 rng(13);
  for (std::size_t k = m.bonds.size(); k > 1; --k) {
    const std::size_t o = rng() % k;
    std::swap(m.bonds.i[k - 1], m.bonds.i[o]);
    std::swap(m.bonds.j[k - 1], m.bonds.j[o]);
  }
  m.bonds.build_incidence(m.particles.size());
  BinaryWriter w;
  m.save(w);
  BinaryReader r(w.bytes().data(), w.bytes().size());
  Model fresh;
  fresh.load(r);
  for (int s = 0; s < 3; ++s) {
    m.step();
    fresh.step();
  }
  EXPECT_EQ(m.state_hash(), fresh.state_hash());
}

}  // namespace
}  // namespace demdfn
