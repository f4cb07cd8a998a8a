#include "solver/kernels/pair_block_windows.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace demdfn {
namespace {

// Slots of the ends of one side of a block in at most two windows, each from the smallest
// end not yet placed (so a block of ends within `lanes` disks needs one): the number of
// windows, 0 where two do not hold them.
int place_ends(const std::int32_t* ends, int lanes, std::int32_t disks, std::int32_t& first,
               std::int32_t& second, int* slot) {
  first = second = 0;
  const std::int32_t last_start = disks - lanes;
  int windows = 0;
  unsigned placed = 0;
  const unsigned all = (1u << lanes) - 1u;
  std::int32_t start[2] = {0, 0};
  while (placed != all) {
    if (windows == 2) return 0;
    std::int32_t lowest = ends[0];
    bool any = false;
    for (int l = 0; l < lanes; ++l)
      if (!((placed >> l) & 1u) && (!any || ends[l] < lowest)) {
        lowest = ends[l];
        any = true;
      }
    start[windows] = std::min(lowest, last_start);
    for (int l = 0; l < lanes; ++l) {
      const std::int64_t o = std::int64_t{ends[l]} - start[windows];
      if (!((placed >> l) & 1u) && o >= 0 && o < lanes) {
        slot[l] = windows * lanes + static_cast<int>(o);
        placed |= 1u << l;
      }
    }
    ++windows;
  }
  first = start[0];
  second = windows == 2 ? start[1] : start[0];
  return windows;
}

// The permute index bytes of a side's slots (PairBlockWindows).
void index_bytes(const int* slot, int lanes, std::uint8_t* bytes) {
  const int per_lane = 8 / lanes;
  for (int l = 0; l < lanes; ++l)
    for (int h = 0; h < per_lane; ++h)
      bytes[l * per_lane + h] = static_cast<std::uint8_t>(slot[l] * per_lane + h);
}

}  // namespace

PairBlockTable pair_block_table(const std::int32_t* i, const std::int32_t* j, std::size_t pairs,
                                std::int32_t disks, int lanes) {
  if ((lanes != 4 && lanes != 8) || disks < lanes)
    throw Error("pair_block_table: blocks of 4 or 8 pairs among at least as many disks");
  const auto n = static_cast<std::size_t>(lanes);
  PairBlockTable table{lanes, disks, 0, std::vector<PairBlockWindows>(pairs / n)};
  for (std::size_t b = 0; b < table.blocks.size(); ++b) {
    PairBlockWindows& e = table.blocks[b];
    int i_slot[8], j_slot[8];
    const int i_windows = place_ends(i + b * n, lanes, disks, e.i_first, e.i_second, i_slot);
    const int j_windows = place_ends(j + b * n, lanes, disks, e.j_first, e.j_second, j_slot);
    if (i_windows > 0) index_bytes(i_slot, lanes, e.i_index);
    if (j_windows > 0) index_bytes(j_slot, lanes, e.j_index);
    e.kind = block_kind(i_windows, j_windows);
  }
  return table;
}

}  // namespace demdfn
