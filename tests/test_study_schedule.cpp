// The study queue's schedule (the cost estimate itself: test_model_cost.cpp): the
// longest-first order, the shard split (every model once, balanced within one model's cost,
// within the longest-processing-time bound of a brute-force optimum) and `--shard K/N`.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>

#include "core/error.hpp"
#include "study/queue_schedule.hpp"

namespace demdfn {
namespace {

TEST(QueueSchedule, LongestFirstKeepsTheOrderOfEqualCosts) {
  EXPECT_EQ(longest_first({3.0, 1.0, 3.0, 5.0, 1.0}), (std::vector<std::size_t>{3, 0, 2, 1, 4}));
  EXPECT_TRUE(longest_first({}).empty());
}

// The smallest possible largest shard, by trying every assignment.
double optimal_makespan(const std::vector<double>& costs, int count) {
  std::vector<int> shard(costs.size(), 0);
  double best = std::numeric_limits<double>::infinity();
  for (;;) {
    std::vector<double> load(static_cast<std::size_t>(count), 0.0);
    for (std::size_t k = 0; k < costs.size(); ++k)
      load[static_cast<std::size_t>(shard[k])] += costs[k];
    best = std::min(best, *std::max_element(load.begin(), load.end()));
    std::size_t k = 0;
    while (k < shard.size() && ++shard[k] == count) shard[k++] = 0;
    if (k == shard.size()) return best;
  }
}

std::vector<double> loads_of(const std::vector<double>& costs, const std::vector<int>& shard,
                             int count) {
  std::vector<double> load(static_cast<std::size_t>(count), 0.0);
  for (std::size_t k = 0; k < costs.size(); ++k)
    load[static_cast<std::size_t>(shard[k])] += costs[k];
  return load;
}

TEST(QueueSchedule, ShardsHoldEveryModelOnceAndBalanceTheWork) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> cost(0.0, 1.0);
  for (int count = 1; count <= 9; ++count)
    for (std::size_t n : {0u, 1u, 5u, 17u, 66u, 1000u}) {
      std::vector<double> costs(n);
      for (double& c : costs) c = cost(rng);
      const std::vector<int> shard = assign_shards(costs, count);
      ASSERT_EQ(shard.size(), n);
      for (int s : shard) ASSERT_TRUE(s >= 0 && s < count);
      EXPECT_EQ(assign_shards(costs, count), shard);  // every shard computes the same split
      if (n == 0) continue;
      const std::vector<double> load = loads_of(costs, shard, count);
      const double largest = *std::max_element(costs.begin(), costs.end());
      EXPECT_LE(*std::max_element(load.begin(), load.end()),
                *std::min_element(load.begin(), load.end()) + largest + 1e-9)
          << count << " shards of " << n;
    }
}

TEST(QueueSchedule, ShardsWithinTheGreedyBoundOfTheOptimum) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> cost(0.1, 10.0);
  for (int trial = 0; trial < 40; ++trial)
    for (int count : {2, 3}) {
      std::vector<double> costs(static_cast<std::size_t>(4 + trial % 5));
      for (double& c : costs) c = cost(rng);
      const std::vector<double> load = loads_of(costs, assign_shards(costs, count), count);
      const double lpt = *std::max_element(load.begin(), load.end());
      // Graham (1969): longest-processing-time first is within 4/3 - 1/(3m) of the optimum.
      EXPECT_LE(lpt, (4.0 / 3.0 - 1.0 / (3.0 * count)) * optimal_makespan(costs, count) + 1e-9);
    }
  // Equal costs: as even as whole models allow, the first shards one more.
  const std::vector<int> even = assign_shards(std::vector<double>(10, 1.0), 4);
  EXPECT_EQ(even, (std::vector<int>{0, 1, 2, 3, 0, 1, 2, 3, 0, 1}));
}

TEST(QueueSchedule, ShardOption) {
  const Shard s = parse_shard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(parse_shard("1/1").count, 1);
  for (const char* bad : {"0/3", "4/3", "a/3", "3", "1/0", "-1/3", "1/3x", "", "/", "2/ 3"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--shard '") + bad + "'"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("1 <= K <= N"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace demdfn
