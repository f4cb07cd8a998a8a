#include "study/queue_schedule.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <numeric>

#include "core/error.hpp"

namespace demdfn {

std::vector<std::size_t> longest_first(const std::vector<double>& costs) {
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  return order;
}

std::vector<int> assign_shards(const std::vector<double>& costs, int count) {
  std::vector<int> shard(costs.size(), 0);
  if (count <= 1) return shard;
  std::vector<double> load(static_cast<std::size_t>(count), 0.0);
  for (std::size_t k : longest_first(costs)) {
    const auto least = std::min_element(load.begin(), load.end()) - load.begin();
    shard[k] = static_cast<int>(least);
    load[static_cast<std::size_t>(least)] += costs[k];
  }
  return shard;
}

Shard parse_shard(std::string_view text) {
  const auto fail = [&]() {
    return Error(fmt::format(
        "--shard '{}': expected K/N with whole numbers 1 <= K <= N, e.g. --shard 2/8", text));
  };
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) throw fail();
  const auto whole = [&](std::string_view part) {
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) throw fail();
    return value;
  };
  const Shard s{whole(text.substr(0, slash)), whole(text.substr(slash + 1))};
  if (s.count < 1 || s.index < 1 || s.index > s.count) throw fail();
  return s;
}

}  // namespace demdfn
