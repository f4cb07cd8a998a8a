// Throughput of a full DEM step (bonds, contacts, gather, integration with damping) in
// particle-steps per second, on the paper model (100 mm x 100 mm, R = 0.5 mm, hexagonal,
// about 11,500 bonded disks) and on about 10^6 disks, for 1 and 2 threads.
// Two variants: "bonded" (intact parallel bonds) and "contacts" (all bonds broken, every
// neighbour pair an unbonded frictional contact in light compression: the contact law and
// its shear history, as LAMMPS' gran/hooke/history).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "config/config.hpp"
#include "core/parallel.hpp"
#include "solver/model.hpp"
#include "solver/model_builder.hpp"

namespace {

using demdfn::Config;
using demdfn::Model;

Config sample_config(double side) {
  Config c;
  c.sample.width = side;
  c.sample.height = side;
  c.packing.radius = 0.5e-3;
  c.solver.damping = 0.7;
  return c;
}

// Models are built once per (size, variant) and copied for each benchmark run.
const Model& prototype(double side, bool contacts) {
  static std::map<std::pair<double, bool>, std::unique_ptr<Model>> cache;
  auto& slot = cache[{side, contacts}];
  if (!slot) {
    slot = std::make_unique<Model>(demdfn::build_model(sample_config(side)));
    if (contacts) {
      for (auto& s : slot->bonds.state) s = demdfn::BondState::broken_tension;
      // Shrink the lattice by 0.001 % so that every neighbour pair overlaps slightly (the
      // sample stays near equilibrium: no rebuilds while it is timed).
      for (std::size_t p = 0; p < slot->particles.size(); ++p) {
        slot->particles.x[p] *= 0.99999;
        slot->particles.y[p] *= 0.99999;
      }
      slot->rebuild_contacts();
    }
  }
  return *slot;
}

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
}

void BM_PaperModelBonded(benchmark::State& s) {
  run_steps(s, 0.1, false);
}
void BM_PaperModelContacts(benchmark::State& s) {
  run_steps(s, 0.1, true);
}
void BM_MillionBonded(benchmark::State& s) {
  run_steps(s, 1.0, false);
}
void BM_MillionContacts(benchmark::State& s) {
  run_steps(s, 1.0, true);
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

BENCHMARK_MAIN();
