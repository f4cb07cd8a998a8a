// The key of an unordered pair of indices: (min << 32) | max, so that sorted keys list the
// pairs in (i, j) order.
#pragma once
#include <algorithm>
#include <cstdint>

namespace demdfn {

inline std::uint64_t pair_key(std::int32_t a, std::int32_t b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

}  // namespace demdfn
