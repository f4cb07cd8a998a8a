// Inserting a Baecher DFN into a bonded hexagonal lattice (couple_fractures): 10^4 fractures
// into 10^6 disks (about 3 x 10^6 bonds), and the paper-sized model (about 11,500 disks) with
// one crack, for 1 and 2 threads. The lattice and its bonds are built once, directly by
// lattice indexing; every iteration restores the intact state outside the timed region.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <memory>

#include "coupling/fracture_coupling.hpp"
#include "dfn/baecher.hpp"
#include "dfn/placements.hpp"
#include "solver/model.hpp"

namespace {

using namespace demdfn;

// nx x ny disks of radius 0.5 (spacing 1, rows sqrt(3)/2 apart, odd rows shifted by 1/2),
// bonded to their six neighbours.
std::unique_ptr<Model> hex_model(int nx, int ny) {
  auto m = std::make_unique<Model>();
  const double row = std::sqrt(3.0) / 2.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m->particles.add(i + (j % 2 ? 0.5 : 0.0), j * row, 0.5, 2650.0, 1.0);
  auto id = [nx](int i, int j) { return static_cast<std::int32_t>(j * nx + i); };
  auto bond = [&](std::int32_t a, std::int32_t b) {
    m->bonds.add(a, b, 1.0, 1, 1, 1, 1, 1, 1, 1, 1);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) bond(id(i, j), id(i + 1, j));
      if (j + 1 < ny) {
        const int left = (j % 2) ? i : i - 1;  // the two disks of the next row touching (i, j)
        if (left >= 0) bond(id(i, j), id(left, j + 1));
        if (left + 1 < nx) bond(id(i, j), id(left + 1, j + 1));
      }
    }
  m->bonds.build_incidence(m->particles.size());
  return m;
}

void reset(Model& m) {
  std::fill(m.bonds.state.begin(), m.bonds.state.end(), BondState::intact);
  std::fill(m.particles.type.begin(), m.particles.type.end(), ParticleType::regular);
  m.joints.clear();
}

Model& big_model() {
  static std::unique_ptr<Model> m = hex_model(1000, 1000);  // 10^6 disks
  return *m;
}

const FractureSet& big_dfn() {
  static const FractureSet f = [] {
    BaecherParams p;
    p.stop = BaecherParams::Stop::count;
    p.count = 10000;
    p.length = LengthDistribution::uniform(5.0, 50.0);  // 5 to 50 disk diameters
    p.seed = 2021;
    return generate_baecher(p, Domain::rectangle(0, 0, 999.5, 999 * std::sqrt(3.0) / 2.0));
  }();
  return f;
}

void run(benchmark::State& state, Model& m, const FractureSet& f) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  CouplingReport r;
  for (auto _ : state) {
    state.PauseTiming();
    reset(m);
    state.ResumeTiming();
    r = couple_fractures(m, f);
    benchmark::DoNotOptimize(r.removed_links);
  }
  state.counters["disks"] = static_cast<double>(m.particles.size());
  state.counters["bonds"] = static_cast<double>(m.bonds.size());
  state.counters["fractures"] = static_cast<double>(f.size());
  state.counters["removed_links"] = static_cast<double>(r.removed_links);
  state.counters["joint_particles"] = static_cast<double>(r.joint_particles.size());
  state.counters["index_s"] = r.seconds_index;
  state.counters["bonds_s"] = r.seconds_bonds;
  state.counters["contacts_s"] = r.seconds_contacts;
  state.counters["apply_s"] = r.seconds_apply;
  state.counters["links_per_s"] =
      benchmark::Counter(static_cast<double>(r.links_tested + r.contacts_tested),
                         benchmark::Counter::kIsIterationInvariantRate);
}

void BM_InsertDfn_1e4Fractures_1e6Disks(benchmark::State& state) {
  run(state, big_model(), big_dfn());
}

void BM_InsertSingleCrack_PaperModel(benchmark::State& state) {
  // 100 mm x 100 mm of R = 0.5 mm disks: 100 x 116 disks; a 50 mm crack at 30 degrees.
  static std::unique_ptr<Model> m = hex_model(100, 116);
  SingleCrackParams p;
  p.length = 50.0;
  p.dip_deg = 30.0;
  static const FractureSet f = single_crack(p, Domain::rectangle(0, 0, 100, 100));
  run(state, *m, f);
}

}  // namespace

// Argument: number of OpenMP threads.
BENCHMARK(BM_InsertDfn_1e4Fractures_1e6Disks)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_InsertSingleCrack_PaperModel)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

BENCHMARK_MAIN();
