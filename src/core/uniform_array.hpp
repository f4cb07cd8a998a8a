// Per-item constants read through an index mask. In a regular packing every bond (or contact)
// holds the same stiffness and strength bits; the hot loops then read item 0 for all items
// (mask 0, one cache line) instead of streaming an array, as LAMMPS keeps per-type constants.
// Where items differ the mask is all ones. The values read are the same bits either way, so
// results do not change.
#pragma once
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace demdfn {

inline constexpr std::size_t kAllItems = ~std::size_t{0};

// Mask for `values`: 0 when every item has the bits of item 0 (or there are none), else all ones.
inline std::size_t uniform_mask(std::span<const double> values) {
  if (values.empty()) return 0;
  const auto first = std::bit_cast<std::uint64_t>(values[0]);
  for (double v : values)
    if (std::bit_cast<std::uint64_t>(v) != first) return kAllItems;
  return 0;
}

// A constant of item k in a hot loop: an array read, or one value held in a register when
// every item shares it.
inline double constant_of(const double* values, std::size_t k) {
  return values[k];
}
inline double constant_of(double value, std::size_t) {
  return value;
}

struct UniformArray {
  const double* data;
  std::size_t mask;
  double operator[](std::size_t k) const { return data[k & mask]; }
};

}  // namespace demdfn
