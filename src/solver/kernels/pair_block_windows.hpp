// PairBlockWindows: where the ends of each block of the bond loop lie, found once for a bond
// list instead of every step (pair_blocks.hpp, with_table_fetches, reads it).
//
// Why: bonds never change their ends (bonds/bond_store.hpp), yet finding a block's windows
// (offsets, range tests, permute positions) took about a third of the AVX2 bond loop's
// instructions, every step. The model keeps the table (solver/model.cpp) and builds it again
// when the bonds' ends may have changed (BondStore::ends_version: new bonds, a rebuilt
// incidence table, a load).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace demdfn {

// The ends of the block of `lanes` consecutive pairs from a multiple of `lanes`: side i from
// one or two windows of `lanes` consecutive disks (i_first, i_second), side j likewise; a side
// that two windows do not hold is read with a gather (a polydisperse packing numbers its disks
// in no spatial order, so there the j ends are). A lane's slot s lies in [0, 2 lanes):
// window s / lanes, disk s % lanes of it. The index bytes are the permute indices of the
// lane's path as they are loaded: with 8 lanes (AVX-512) byte l is s; with 4 (AVX2), whose
// permute moves 32-bit halves, bytes 2 l and 2 l + 1 are 2 s and 2 s + 1.
struct PairBlockWindows {
  std::int32_t i_first = 0, i_second = 0, j_first = 0, j_second = 0;
  std::uint8_t i_index[8] = {}, j_index[8] = {};
  std::uint8_t kind = 0;  // block_kind of the sides' windows
};

// How many windows each side of a block has, 0 for a side read with a gather (the kind of
// PairBlockWindows; 0: both gathered).
constexpr std::uint8_t block_kind(int i_windows, int j_windows) {
  return static_cast<std::uint8_t>(i_windows + 3 * j_windows);
}

// The table of a pair list's blocks for a path of `lanes` lanes (4 or 8), ends i and j among
// `disks` disks (disks >= lanes): one entry per whole block, windows kept inside the arrays.
struct PairBlockTable {
  int lanes = 0;  // 0: no table
  std::int32_t disks = 0;
  std::uint64_t ends_version = 0;  // of the bond list it was built from (BondStore)
  std::vector<PairBlockWindows> blocks;
};
PairBlockTable pair_block_table(const std::int32_t* i, const std::int32_t* j, std::size_t pairs,
                                std::int32_t disks, int lanes);

// Whether the bond loop of a path with `lanes` lanes (0: no blocks) reads its blocks' windows
// from a table among `disks` disks: the windows of consecutive disks must fit.
constexpr bool reads_block_table(int lanes, std::size_t disks) {
  return lanes > 0 && disks >= static_cast<std::size_t>(lanes);
}

}  // namespace demdfn
