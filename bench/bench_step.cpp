// Throughput of a full DEM step (bonds, contacts, gather, integration with damping) in
// particle-steps per second, on the models of bench_models.hpp (the paper model and about
// 10^6 disks, bonded and all-contact variants), for 1 and 2 threads, and on bonded lattices
// of the sizes between them (BM_BondedBySide, side in mm, one thread: about 26,000, 72,000,
// 141,000 and 288,000 disks, where the pair kernels start to stream their force records,
// solver/kernels/step_kernels.hpp), and on bonded polydisperse packings (BM_PolydisperseBonded,
// side in mm, one thread: about 2,900 and 11,600 disks), on the kernel path that DEMDFN_ISA
// forces (else the best this processor runs), which each result's label names.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>

#include "bench_models.hpp"
#include "core/instruction_set.hpp"
#include "core/parallel.hpp"

namespace {

using demdfn::Model;
using demdfn::bench::prototype;

int threads(const benchmark::State& s) {
  return static_cast<int>(s.range(0));
}

void run_steps(benchmark::State& state, Model m, int threads) {
  demdfn::set_thread_count(threads);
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
  run_steps(s, prototype(demdfn::bench::kPaperSide, false), threads(s));
}
void BM_PaperModelContacts(benchmark::State& s) {
  run_steps(s, prototype(demdfn::bench::kPaperSide, true), threads(s));
}
void BM_MillionBonded(benchmark::State& s) {
  run_steps(s, prototype(demdfn::bench::kMillionSide, false), threads(s));
}
void BM_MillionContacts(benchmark::State& s) {
  run_steps(s, prototype(demdfn::bench::kMillionSide, true), threads(s));
}
void BM_BondedBySide(benchmark::State& s) {
  const double side = static_cast<double>(s.range(0)) * 1e-3;
  run_steps(s, prototype(side, false), 1);
}
void BM_PolydisperseBonded(benchmark::State& s) {
  run_steps(s, demdfn::bench::polydisperse_prototype(static_cast<double>(s.range(0)) * 1e-3), 1);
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
BENCHMARK(BM_BondedBySide)
    ->Arg(150)
    ->Arg(250)
    ->Arg(350)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
BENCHMARK(BM_PolydisperseBonded)
    ->Arg(50)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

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
