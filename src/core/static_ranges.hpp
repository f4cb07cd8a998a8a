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

// Calls body(begin, end) for each thread's range and returns the per-range results in range
// order. One range (the caller's thread) when n is below parallel_min().
template <class Result, class Body>
std::vector<Result> for_static_ranges(std::size_t n, Body body) {
  if (n <= parallel_min() || omp_get_max_threads() == 1) return {body(std::size_t{0}, n)};
  std::vector<Result> results(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto count = static_cast<std::size_t>(omp_get_num_threads());
    if (t < results.size()) results[t] = body(n * t / count, n * (t + 1) / count);
  }
  return results;
}

}  // namespace demdfn
