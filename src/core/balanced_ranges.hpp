// Runs a loop body over [0, n) in parallel, cut into fixed chunks that are balanced between
// the threads by stealing. Each thread starts on its own contiguous share of the chunks and
// runs it front to back (so each thread streams long runs of memory, as with one static range
// per thread); a thread that has finished its share takes chunks from the back of a share
// still in progress. On a shared machine one core is often slower for a while, and parts of
// an array can stream at different speeds: with one static range per thread, every loop then
// waited for the slower thread (about 10 % of a 2-thread step at 10^6 disks).
//
// Which thread runs a chunk depends on timing; the chunks do not, and every item is run by
// exactly one call, so a body that writes only to the slots of its own items gives the same
// bits for any thread count and schedule.
//
// The hot kernels of a step take their arrays as a plain struct copied into the call, not as
// OpenMP shared variables: those are reached through a pointer into the caller's frame, and
// the compiler must then reload every array pointer after each store through a double*.
// Reductions are left to the caller: each chunk returns its own result, which the caller
// combines with an order-independent operation (max, integer sum).
#pragma once
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/parallel.hpp"

namespace demdfn {

namespace detail {

// Chunks per thread: a thread left idle waits at most for one chunk of another. Fewer (down
// to one, a static partition) where chunks would be shorter than kMinChunk items: each chunk
// costs a claim and a fresh start of the hardware prefetch streams.
inline constexpr std::size_t kMostChunksPerThread = 32;
inline constexpr std::size_t kMinChunk = 2048;
// Chunk boundaries are multiples of this many items, so that two threads never write to
// the same cache line of a field (64 one-byte states, or 8 cache lines of doubles).
inline constexpr std::size_t kChunkAlign = 64;

// The chunks [front, back) of one thread's share not yet taken, packed in one word so that
// the owner (taking the front) and a thief (taking the back) claim with one compare-exchange.
struct alignas(128) ChunkShare {  // 128: adjacent-line prefetch pairs 64-byte lines
  std::atomic<std::uint64_t> range{0};

  void reset(std::uint32_t front, std::uint32_t back) {
    range.store((std::uint64_t{front} << 32) | back, std::memory_order_relaxed);
  }
  // Takes a chunk from the front (owner) or the back (thief); false when none is left.
  bool take(bool from_front, std::uint32_t& chunk) {
    std::uint64_t r = range.load(std::memory_order_relaxed);
    for (;;) {
      const auto front = static_cast<std::uint32_t>(r >> 32), back = static_cast<std::uint32_t>(r);
      if (front >= back) return false;
      const std::uint64_t next = from_front ? r + (std::uint64_t{1} << 32) : r - 1;
      if (range.compare_exchange_weak(r, next, std::memory_order_relaxed)) {
        chunk = from_front ? front : back - 1;
        return true;
      }
    }
  }
};

// How [0, n) is cut: one chunk on the caller's thread when n is at most parallel_min(), one
// thread is set, or no further level of parallel regions can be active (a call from inside
// a parallel region with nesting off); else chunks of `size` items (the last one shorter).
struct ChunkPlan {
  std::size_t threads, size, count;

  explicit ChunkPlan(std::size_t n) : threads(static_cast<std::size_t>(omp_get_max_threads())) {
    if (n <= parallel_min() || threads == 1 ||
        omp_get_active_level() >= omp_get_max_active_levels()) {
      size = n;
      count = 1;
      return;
    }
    const std::size_t per_thread =
        std::clamp<std::size_t>(n / (threads * kMinChunk), 1, kMostChunksPerThread);
    const std::size_t even = (n + threads * per_thread - 1) / (threads * per_thread);
    size = (even + kChunkAlign - 1) / kChunkAlign * kChunkAlign;
    count = (n + size - 1) / size;
  }
  bool serial() const { return count == 1; }
};

template <class Body>
void run_chunks(const ChunkPlan& plan, std::size_t n, Body body) {
  if (plan.serial()) {
    body(std::size_t{0}, n, std::size_t{0});
    return;
  }
  const std::size_t threads = plan.threads, size = plan.size, chunks = plan.count;
  std::vector<ChunkShare> shares(threads);
  for (std::size_t t = 0; t < threads; ++t)
    shares[t].reset(static_cast<std::uint32_t>(chunks * t / threads),
                    static_cast<std::uint32_t>(chunks * (t + 1) / threads));
  auto run = [&](std::uint32_t c) {
    body(c * size, std::min(n, (c + std::size_t{1}) * size), std::size_t{c});
  };
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num()) % threads;
    std::uint32_t c = 0;
    while (shares[t].take(true, c)) run(c);
    // Then help the others, nearest share first (a thread the runtime did not start leaves
    // its whole share to be taken this way).
    for (std::size_t k = 1; k < threads; ++k)
      while (shares[(t + k) % threads].take(false, c)) run(c);
  }
}

}  // namespace detail

// Calls body(begin, end, chunk) for each chunk of [0, n), chunk = 0, 1, ... in item order.
template <class Body>
void for_each_balanced_range(std::size_t n, Body body) {
  detail::run_chunks(detail::ChunkPlan(n), n, body);
}

// As for_each_balanced_range, with body(begin, end) returning a result per chunk; returns
// the results in chunk order.
template <class Result, class Body>
std::vector<Result> for_balanced_ranges(std::size_t n, Body body) {
  const detail::ChunkPlan plan(n);
  std::vector<Result> results(plan.count);
  detail::run_chunks(plan, n, [&](std::size_t begin, std::size_t end, std::size_t c) {
    results[c] = body(begin, end);
  });
  return results;
}

}  // namespace demdfn
