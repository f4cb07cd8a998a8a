// Throughput of a full DEM step (bonds, contacts, gather, integration with damping) in
// particle-steps per second, on the models of bench_models.hpp (the paper model and about
// 10^6 disks, bonded and all-contact variants), for 1 and 2 threads, on the kernel path that
// DEMDFN_ISA forces (else the best this processor runs), which each result's label names.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>

#include "bench_models.hpp"
#include "core/instruction_set.hpp"
#include "core/parallel.hpp"

namespace {

using demdfn::Model;
using demdfn::bench::prototype;

void run_steps(benchmark::State& state, double side, bool contacts) {
  const int threads = static_cast<int>(state.range(0));
  demdfn::set_thread_count(threads);
  Model m = prototype(side, contacts);
  m.step();  // warm up (first rebuild, page faults)
  for (auto _ : state) m.step();
  const double n = static_cast<double>(m.particles.size());
  state.counters["particles"] = n;
  state.counters["threads"] = threads;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rebuilds"] = static_cast<double>(m.rebuild_count());
  state.SetLabel(demdfn::name_of(demdfn::kernel_instruction_set()));  // the kernel path that ran
}

void BM_PaperModelBonded(benchmark::State& s) {
  run_steps(s, demdfn::bench::kPaperSide, false);
}
void BM_PaperModelContacts(benchmark::State& s) {
  run_steps(s, demdfn::bench::kPaperSide, true);
}
void BM_MillionBonded(benchmark::State& s) {
  run_steps(s, demdfn::bench::kMillionSide, false);
}
void BM_MillionContacts(benchmark::State& s) {
  run_steps(s, demdfn::bench::kMillionSide, true);
}

}  // namespace

BENCHMARK(BM_PaperModelBonded)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_PaperModelContacts)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_MillionBonded)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);
BENCHMARK(BM_MillionContacts)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(5.0);

// As BENCHMARK_MAIN, after checking the kernel path DEMDFN_ISA asks for (an unknown or, on
// this processor, missing path is an error before any benchmark runs).
int main(int argc, char** argv) {
  try {
    demdfn::kernel_instruction_set();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "demdfn_bench: %s\n", e.what());
    return 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
