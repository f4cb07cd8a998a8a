// CSR incidence from particles to the pairwise interactions (bonds, contacts) they take part
// in. Forces are computed per interaction into interaction-indexed arrays and then gathered
// per particle in the fixed order of this table: no atomics, the same sums for any number of
// threads.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace demdfn {

struct Incidence {
  std::vector<std::uint32_t> offsets;  // size particles + 1
  // entry = 2 * interaction index + side (0: the particle is "i", 1: it is "j")
  std::vector<std::uint32_t> entries;

  // Builds the table for interactions (i[k], j[k]); j[k] < 0 means a one-sided interaction
  // (a wall contact). Entries of each particle are sorted by interaction index.
  void build(std::size_t particle_count, std::span<const std::int32_t> i,
             std::span<const std::int32_t> j);
};

}  // namespace demdfn
