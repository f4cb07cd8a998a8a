// How many steps a run may ask for, tied to what can run on a machine: a bound on every step
// count and interval, and a bound on a run's whole work (disks x steps). Checked by the
// config's descriptor tables (config_sections.cpp), `demdfn run --checkpoint-every` and
// `run`/`validate` (job/run_check.hpp).
#pragma once
#include <cstdint>

namespace demdfn {

// The most steps any step count or interval may name (solver.steps, test.ramp_steps,
// output.vtk_interval, run --checkpoint-every, ...): 10^12. Even a model of 23 disks takes
// 3.2 us a step (one thread, AVX-512 kernels, a loaded 2-core machine), so 10^12 steps are more
// than a month of one model; step counts up to it are exact in a double (the estimates').
inline constexpr std::int64_t kMaxSteps = 1'000'000'000'000;

// The most work a run may ask for, in particle-steps (estimated disks x solver.steps): 1e17,
// about a year at 3e9 particle-steps/s, 30 times the fastest this program has run
// (bench/results/step_throughput_history.csv: 1.0e8 on 2 cores).
inline constexpr double kMaxParticleSteps = 1e17;

}  // namespace demdfn
