// The chunked, work-stealing parallel loop of the step: every item is run exactly once, the
// chunks tile [0, n) in order with aligned boundaries, and per-chunk results come back in
// chunk order, also when one thread is held up and the other must steal its chunks.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <numeric>
#include <thread>
#include <vector>

#include "core/balanced_ranges.hpp"
#include "core/parallel.hpp"

namespace {

using demdfn::for_balanced_ranges;
using demdfn::for_each_balanced_range;

// Sets threads and parallel_min for one test, and restores them.
class BalancedRanges : public ::testing::Test {
 protected:
  void SetUp() override {
    saved_threads_ = demdfn::thread_count();
    saved_min_ = demdfn::parallel_min();
    demdfn::set_thread_count(2);
    demdfn::set_parallel_min(0);
  }
  void TearDown() override {
    demdfn::set_thread_count(saved_threads_);
    demdfn::set_parallel_min(saved_min_);
  }
  int saved_threads_ = 1;
  unsigned long saved_min_ = 0;
};

struct Call {
  std::size_t begin, end, chunk;
  int thread;
};

// Runs the loop over n items. With slow_thread >= 0, that thread's first chunk waits until
// another thread has run more than half of all chunks (so the other one must have taken some
// from the slow thread's share), whatever the load on the machine; `team` gets the team size.
std::vector<Call> record_calls(std::size_t n, int slow_thread, std::vector<int>& visits,
                               std::atomic<int>* team = nullptr) {
  visits.assign(n, 0);
  std::vector<Call> calls;
  std::atomic_flag lock = ATOMIC_FLAG_INIT;
  std::atomic<std::size_t> others_done{0};
  std::atomic<bool> waited{false};
  for_each_balanced_range(n, [&](std::size_t begin, std::size_t end, std::size_t chunk) {
    const int t = omp_get_thread_num();
    if (team) team->store(omp_get_num_threads());
    if (t == slow_thread && omp_get_num_threads() > 1 && !waited.exchange(true)) {
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
      while (others_done.load() <= n / 2048 / 2 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    for (std::size_t k = begin; k < end; ++k) ++visits[k];
    while (lock.test_and_set(std::memory_order_acquire)) {
    }
    calls.push_back({begin, end, chunk, t});
    lock.clear(std::memory_order_release);
    if (t != slow_thread) others_done.fetch_add(1);
  });
  return calls;
}

TEST_F(BalancedRanges, EveryItemRunsOnceInAlignedChunksThatTileTheRange) {
  for (const std::size_t n : {0UL, 1UL, 511UL, 512UL, 513UL, 100000UL, 1000003UL}) {
    std::vector<int> visits;
    std::vector<Call> calls = record_calls(n, -1, visits);
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(visits[k], 1) << "n " << n << " item " << k;
    std::sort(calls.begin(), calls.end(),
              [](const Call& a, const Call& b) { return a.chunk < b.chunk; });
    std::size_t next = 0;
    for (std::size_t c = 0; c < calls.size(); ++c) {
      EXPECT_EQ(calls[c].chunk, c);
      EXPECT_EQ(calls[c].begin, next);
      if (n > 0) {
        EXPECT_GT(calls[c].end, calls[c].begin);
      }
      if (calls[c].end != n) {
        EXPECT_EQ(calls[c].end % 64, 0U) << "a boundary inside a cache line of one-byte fields";
      }
      next = calls[c].end;
    }
    EXPECT_EQ(next, n);
  }
}

TEST_F(BalancedRanges, AnIdleThreadTakesTheChunksOfABusyOne) {
  const std::size_t n = 64 * 2048;  // 64 chunks of 2048, 32 in each share
  for (const int slow : {0, 1}) {
    std::vector<int> visits;
    std::atomic<int> team{0};
    const std::vector<Call> calls = record_calls(n, slow, visits, &team);
    if (team.load() < 2)
      GTEST_SKIP() << "the OpenMP runtime started " << team.load() << " thread(s), not 2";
    ASSERT_EQ(calls.size(), 64U);
    std::size_t by_other = 0;
    for (const Call& c : calls) by_other += c.thread != slow;
    EXPECT_GT(by_other, 32U) << "slow thread " << slow;
    for (int v : visits) ASSERT_EQ(v, 1);
    // The slow thread ran only chunks from the front of its own share, in order.
    std::size_t expected = slow == 0 ? 0 : 32;
    for (const Call& c : calls)
      if (c.thread == slow) {
        EXPECT_EQ(c.chunk, expected++);
      }
  }
}

TEST_F(BalancedRanges, InsideAParallelRegionWithoutNestingEachCallIsOneSerialRange) {
  const int saved_levels = omp_get_max_active_levels();
  omp_set_max_active_levels(1);  // nesting off: a loop inside a parallel region cannot fork
  std::vector<std::size_t> calls(2, 0), items(2, 0);
  int team = 0;
#pragma omp parallel num_threads(2)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    if (t == 0) team = omp_get_num_threads();
    for_each_balanced_range(100000, [&](std::size_t begin, std::size_t end, std::size_t) {
      ++calls[t];
      items[t] += end - begin;
    });
  }
  omp_set_max_active_levels(saved_levels);
  if (team < 2) GTEST_SKIP() << "the OpenMP runtime started " << team << " thread(s), not 2";
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(calls[t], 1U) << "thread " << t;
    EXPECT_EQ(items[t], 100000U) << "thread " << t;
  }
}

TEST_F(BalancedRanges, ResultsComeBackInChunkOrder) {
  const std::size_t n = 200000;
  struct Part {
    std::size_t begin = 0;
    std::uint64_t sum = 0;
  };
  const std::vector<Part> parts =
      for_balanced_ranges<Part>(n, [](std::size_t begin, std::size_t end) {
        Part p{begin, 0};
        for (std::size_t k = begin; k < end; ++k) p.sum += k;
        return p;
      });
  ASSERT_GT(parts.size(), 1U);
  std::uint64_t total = 0;
  for (std::size_t c = 0; c < parts.size(); ++c) {
    if (c > 0) {
      EXPECT_GT(parts[c].begin, parts[c - 1].begin) << "chunk " << c;
    }
    total += parts[c].sum;
  }
  EXPECT_EQ(parts[0].begin, 0U);
  EXPECT_EQ(total, std::uint64_t{n} * (n - 1) / 2);
}

TEST_F(BalancedRanges, OneThreadOrAShortLoopIsOneCallOnTheCallersThread) {
  demdfn::set_parallel_min(1000);
  std::vector<int> visits;
  std::vector<Call> calls = record_calls(1000, -1, visits);
  ASSERT_EQ(calls.size(), 1U);
  EXPECT_EQ(calls[0].begin, 0U);
  EXPECT_EQ(calls[0].end, 1000U);
  EXPECT_EQ(calls[0].thread, 0);
  demdfn::set_parallel_min(0);
  demdfn::set_thread_count(1);
  calls = record_calls(100000, -1, visits);
  ASSERT_EQ(calls.size(), 1U);
  EXPECT_EQ(calls[0].end, 100000U);
}

}  // namespace
