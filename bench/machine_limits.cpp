#include "machine_limits.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "core/column.hpp"

namespace demdfn::bench {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// 12 chains of v = v * m + a per lane width, each step one multiplication and one addition
// per lane: enough independent chains to fill the pipelines of current x86 cores. Compiled
// for each path's registers; the result is returned so that nothing is optimized away.
template <int Lanes>
using Vector [[gnu::vector_size(Lanes * sizeof(double))]] = double;

template <int Lanes>
[[gnu::always_inline]] inline double run_chains(long rounds) {
  using V = Vector<Lanes>;
  V v[12];
  for (int c = 0; c < 12; ++c) v[c] = V{} + (1.0 + 1e-3 * c);
  const V m = V{} + 0.999999, a = V{} + 1e-6;
  for (long r = 0; r < rounds; ++r)
    for (int c = 0; c < 12; ++c) v[c] = v[c] * m + a;
  double s = 0.0;
  for (int c = 0; c < 12; ++c)
    for (int l = 0; l < Lanes; ++l) s += v[c][l];
  return s;
}

// Each inlines run_chains, compiled for its own registers.
[[gnu::noinline]] double chains_portable(long rounds) {
  return run_chains<2>(rounds);
}
#if defined(__x86_64__)
[[gnu::noinline, gnu::target("arch=x86-64-v3")]] double chains_avx2(long rounds) {
  return run_chains<4>(rounds);
}
[[gnu::noinline, gnu::target("arch=x86-64-v4")]] double chains_avx512(long rounds) {
  return run_chains<8>(rounds);
}
#endif

int lanes_of(InstructionSet set) {
  return set == InstructionSet::avx512 ? 8 : set == InstructionSet::avx2 ? 4 : 2;
}

double chains(InstructionSet set, long rounds) {
#if defined(__x86_64__)
  if (set == InstructionSet::avx512) return chains_avx512(rounds);
  if (set == InstructionSet::avx2) return chains_avx2(rounds);
#endif
  return chains_portable(rounds);
}

}  // namespace

double triad_gb_per_s(int threads) {
  const std::size_t n = std::size_t{1} << 24;  // 3 x 128 MiB
  Column<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  double best = 0.0;
  for (int pass = 0; pass < 6; ++pass) {
    const auto start = std::chrono::steady_clock::now();
    double* __restrict pa = a.data();
    const double* __restrict pb = b.data();
    const double* __restrict pc = c.data();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t k = 0; k < n; ++k) pa[k] = pb[k] + s * pc[k];
    const double t = seconds_since(start);
    if (pass > 0) best = std::max(best, 24.0 * static_cast<double>(n) / t * 1e-9);  // 0: faults
  }
  return best + 0.0 * a[n / 2];
}

double peak_gflop_per_s(InstructionSet set, int threads) {
  const long rounds = 20'000'000;
  double best = 0.0;
  for (int pass = 0; pass < 3; ++pass) {
    double sink = 0.0;
    const auto start = std::chrono::steady_clock::now();
#pragma omp parallel num_threads(threads) reduction(+ : sink)
    sink += chains(set, rounds);
    const double t = seconds_since(start);
    const double flops = 2.0 * 12.0 * lanes_of(set) * static_cast<double>(rounds) * threads;
    best = std::max(best, flops / t * 1e-9 + 0.0 * sink);
  }
  return best;
}

}  // namespace demdfn::bench
