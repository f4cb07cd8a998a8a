// A run of one config into a self-contained output folder: builds the model, runs it with
// frames, progress, checkpoints and stop requests, and writes every output (docs/outputs.md).
// `demdfn run` is a thin wrapper around this.
#pragma once
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "config/config.hpp"

namespace demdfn {

// The automatic checkpoint interval: a tenth of the run's steps, at least this many steps.
inline constexpr std::uint64_t kCheckpointsPerRun = 10;
inline constexpr std::uint64_t kMinCheckpointInterval = 1000;

struct RunJobOptions {
  std::filesystem::path out;              // output folder (created)
  int threads = 0;                        // 0: config's solver.threads, then OpenMP default
  std::uint64_t checkpoint_interval = 0;  // steps; 0: automatic (kCheckpointsPerRun a run)
  double time_limit_seconds = 0.0;        // wall clock; 0: none. On expiry: checkpoint, stop.
  bool progress = true;                   // progress lines on stderr
  std::function<bool()> stop_requested;   // e.g. set by SIGINT/SIGTERM
};

enum class RunJobStatus { finished, stopped };

struct RunJobResult {
  RunJobStatus status = RunJobStatus::finished;
  std::uint64_t steps = 0;
  std::uint64_t state_hash = 0;
};

// Starts a new run of `config` (its resolved form is written to out/config.toml).
RunJobResult run_job(const Config& config, const RunJobOptions& options);
// Continues the run in `folder` from its checkpoint; the config is read from the folder.
RunJobResult resume_job(const std::filesystem::path& folder, RunJobOptions options);

}  // namespace demdfn
