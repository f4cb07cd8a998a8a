// PairBlockWindows: where the ends of each block of the bond loop lie, found once for a bond
// list instead of every step (pair_blocks.hpp, with_table_fetches, reads it).
//
// Why: bonds never change their ends (bonds/bond_store.hpp), yet finding a block's windows
// (offsets, range tests, permute positions) took about a third of the AVX2 bond loop's
// instructions, every step. The table is built where the model's other derived constants are
// (solver/model.cpp, constant masks), dropped with them on a rebuild request or a load, and
// built again when the bonds' ends change (BondStore::ends_version).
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

}  // namespace demdfn
