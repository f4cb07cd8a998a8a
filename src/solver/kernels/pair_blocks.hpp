// Building blocks of the block kernels (bond_loop_blocks.hpp, contact_loop_blocks.hpp), over
// the lanes of an instruction set L (vector_traits_avx2.hpp: 4, vector_traits_avx512.hpp: 8):
// a block is L::lanes consecutive pairs (bonds or contacts), one per lane.
//
// Pairs are stored in the order of their first disk, and in a packing the pairs of a block
// join a few nearby disks to a few others, so each end's indices fall in one or two windows
// of L::lanes consecutive disks: plain loads and permutes give the values a gather would,
// and a gather costs several times a load (on AMD cores AVX2's much more). A block whose
// ends do not fit falls back to gathers. Internal linkage, as in step_loops.hpp.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "bonds/bond_store.hpp"
#include "core/uniform_array.hpp"
#include "solver/kernels/pair_block_windows.hpp"

namespace demdfn {
namespace {

// Where the ends of a block lie: in one or two windows of consecutive disks, or neither
// (windows 0: the block is read with gathers). The first window starts at lane 0's disk, the
// second at the first lane outside it: for pairs sorted by their first disk that is where each
// cluster of ends begins, and finding the windows this way costs a few scalar operations where
// reductions cost as much as the pair law itself.
template <class L>
class EndWindows {
 public:
  // The L::lanes indices at `ends`; disk_count >= L::lanes, so both windows lie in the arrays.
  EndWindows(const std::int32_t* ends, std::int32_t disk_count) : index(L::load_index(ends)) {
    const std::int32_t last_start = disk_count - L::lanes;
    first = std::min(ends[0], last_start);
    typename L::Mask first_mask;
    const unsigned first_lanes = L::window(index, first, first_position, first_mask);
    if (first_lanes == L::all_lanes) {
      windows = 1;
      return;
    }
    second = std::min(ends[__builtin_ctz(~first_lanes & L::all_lanes)], last_start);
    const unsigned second_lanes = L::window(index, second, second_position, second_mask);
    windows = (first_lanes | second_lanes) == L::all_lanes ? 2 : 0;
  }

  typename L::Index index;
  typename L::Position first_position{}, second_position{};  // lane -> position in its window
  typename L::Mask second_mask{};                            // lanes read from the second window
  std::int32_t first = 0, second = 0;                        // windows' first disks
  int windows = 0;
};

// Reads values[index[l]] for the lanes of a block, in the three ways EndWindows allows. The
// block's code is compiled for each pair of ways (with_end_fetches), so that reading a field
// is one load and a permute, or two and two permutes, without a branch.
template <class L>
class OneWindow {
 public:
  explicit OneWindow(const EndWindows<L>& w) : first_(w.first), position_(w.first_position) {}
  OneWindow(std::int32_t first, typename L::Position position)
      : first_(first), position_(position) {}
  typename L::V operator()(const double* values) const {
    return L::permute(L::load(values + first_), position_);
  }

 private:
  std::int32_t first_;
  typename L::Position position_;
};

template <class L>
class TwoWindows {
 public:
  explicit TwoWindows(const EndWindows<L>& w)
      : first_(w.first),
        second_(w.second),
        first_position_(w.first_position),
        second_position_(w.second_position),
        second_mask_(w.second_mask) {}
  typename L::V operator()(const double* values) const {
    return L::permute2(L::load(values + first_), first_position_, L::load(values + second_),
                       second_position_, second_mask_);
  }

 private:
  std::int32_t first_, second_;
  typename L::Position first_position_, second_position_;
  typename L::Mask second_mask_;
};

// Two windows as a table entry gives them (pair_block_windows.hpp): one index for both.
template <class L>
class TableTwoWindows {
 public:
  TableTwoWindows(std::int32_t first, std::int32_t second, typename L::Position index)
      : first_(first), second_(second), index_(index) {}
  typename L::V operator()(const double* values) const {
    return L::from_windows(L::load(values + first_), L::load(values + second_), index_);
  }

 private:
  std::int32_t first_, second_;
  typename L::Position index_;
};

template <class L>
class GatherFetch {
 public:
  explicit GatherFetch(const EndWindows<L>& w) : index_(w.index) {}
  explicit GatherFetch(typename L::Index index) : index_(index) {}
  typename L::V operator()(const double* values) const { return L::gather(values, index_); }

 private:
  typename L::Index index_;
};

// Runs block(a, b) with the fetches of both ends of the pairs at i and j: windows where they
// fit (in a packing the first ends mostly fit one, the second ends two), else gathers.
template <class L, class Block>
void with_end_fetches(const std::int32_t* i, const std::int32_t* j, std::int32_t disk_count,
                      Block block) {
  const EndWindows<L> a(i, disk_count), b(j, disk_count);
  if (a.windows == 1 && b.windows == 2) return block(OneWindow<L>(a), TwoWindows<L>(b));
  if (a.windows == 1 && b.windows == 1) return block(OneWindow<L>(a), OneWindow<L>(b));
  if (a.windows == 2 && b.windows == 2) return block(TwoWindows<L>(a), TwoWindows<L>(b));
  if (a.windows == 2 && b.windows == 1) return block(TwoWindows<L>(a), OneWindow<L>(b));
  block(GatherFetch<L>(a), GatherFetch<L>(b));
}

// with_end_fetches with the windows of the block's table entry `e` (pair_block_windows.hpp),
// for the pairs at i and j.
template <class L, class Block>
void with_table_fetches(const PairBlockWindows& e, const std::int32_t* i, const std::int32_t* j,
                        Block block) {
  using One = OneWindow<L>;
  using Two = TableTwoWindows<L>;
  switch (e.kind) {
    case block_kind(1, 2):
      return block(One(e.i_first, L::table_index(e.i_index)),
                   Two(e.j_first, e.j_second, L::table_index(e.j_index)));
    case block_kind(1, 1):
      return block(One(e.i_first, L::table_index(e.i_index)),
                   One(e.j_first, L::table_index(e.j_index)));
    case block_kind(2, 2):
      return block(Two(e.i_first, e.i_second, L::table_index(e.i_index)),
                   Two(e.j_first, e.j_second, L::table_index(e.j_index)));
    case block_kind(2, 1):
      return block(Two(e.i_first, e.i_second, L::table_index(e.i_index)),
                   One(e.j_first, L::table_index(e.j_index)));
    case block_kind(1, 0):
      return block(One(e.i_first, L::table_index(e.i_index)), GatherFetch<L>(L::load_index(j)));
    case block_kind(2, 0):
      return block(Two(e.i_first, e.i_second, L::table_index(e.i_index)),
                   GatherFetch<L>(L::load_index(j)));
    default:  // both gathered, or a j side in windows beside an i side gathered (rare: pairs
              // are stored by their first disk)
      return block(GatherFetch<L>(L::load_index(i)), GatherFetch<L>(L::load_index(j)));
  }
}

// The table of the blocks of a loop over pairs [begin, end), where `table` (may be null) holds
// those blocks for this path and these disks: a loop from a multiple of L::lanes; else null.
template <class L>
const PairBlockWindows* blocks_of(const PairBlockTable* table, std::int32_t disks,
                                  std::size_t begin, std::size_t end) {
  if (!table || table->lanes != L::lanes || table->disks != disks || begin % L::lanes != 0 ||
      end / L::lanes > table->blocks.size())
    return nullptr;
  return table->blocks.data() + begin / L::lanes;
}

// Constants of a block's pairs or of their end disks: one value in a register, or read per
// item (step_loops.hpp, BondConstants).
template <class L>
typename L::V pair_values(double value, std::size_t) {
  return L::set1(value);
}
template <class L>
typename L::V pair_values(const double* values, std::size_t k) {
  return L::load(values + k);
}
template <class L, class Fetch>
typename L::V disk_values(double value, const Fetch&) {
  return L::set1(value);
}
template <class L, class Fetch>
typename L::V disk_values(const double* values, const Fetch& fetch) {
  return fetch(values);
}

// A per-pair constant of the pairs from k that may be shared by all (mask 0).
template <class L>
typename L::V uniform_values(const UniformArray& values, std::size_t k) {
  return values.mask == 0 ? L::set1(values.data[0]) : L::load(values.data + k);
}

// Whether a block loop writes its force records from `first` on with non-temporal stores
// (L::store_pair_forces<true>): where the kernel asks for it (stream_forces, step_kernels.hpp)
// and the stores' alignment holds. The loop then ends with a store fence, so that the records
// are in memory before another thread's gather reads them.
template <class L>
bool streams_records(bool stream_forces, const PairForce* first) {
  return stream_forces && reinterpret_cast<std::uintptr_t>(first) % L::stream_alignment == 0;
}

}  // namespace
}  // namespace demdfn
