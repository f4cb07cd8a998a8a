// Runs a loop body on a static partition of [0, n): one contiguous range per thread.
// The hot kernels of a step take their arrays as a plain struct copied into the call, not as
// OpenMP shared variables: those are reached through a pointer into the caller's frame, and
// the compiler must then reload every array pointer after each store through a double*.
// Reductions are left to the caller: each range returns its own result, which the caller
// combines with an order-independent operation (max, integer sum).
#pragma once
#include <cstddef>
#include <vector>

#include <omp.h>

#include "core/parallel.hpp"

namespace demdfn {

// Calls body(begin, end) for each thread's range: one range (the caller's thread) when n is
// below parallel_min(), else n split evenly over the threads.
template <class Body>
void for_each_static_range(std::size_t n, Body body) {
  if (n <= parallel_min() || omp_get_max_threads() == 1) {
    body(std::size_t{0}, n, std::size_t{0});
    return;
  }
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto count = static_cast<std::size_t>(omp_get_num_threads());
    body(n * t / count, n * (t + 1) / count, t);
  }
}

// As for_each_static_range, with body(begin, end) returning a result per range; returns the
// results in range order (default-constructed for threads the runtime did not start).
template <class Result, class Body>
std::vector<Result> for_static_ranges(std::size_t n, Body body) {
  std::vector<Result> results(static_cast<std::size_t>(omp_get_max_threads()));
  for_each_static_range(n, [&](std::size_t begin, std::size_t end, std::size_t t) {
    if (t < results.size()) results[t] = body(begin, end);
  });
  return results;
}

}  // namespace demdfn
