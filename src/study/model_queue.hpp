// Runs a study's models: several at once (one thread each; models are independent, so each
// stays bit-identical to a single run), skipping those already finished with the same
// configuration and resuming those interrupted (their checkpoints). The longest models (by
// estimated cost, model_cost.hpp) start first. A progress line is printed as each model ends
// (queue_progress.hpp). A model that fails is reported and the others go on. The MPI ranks
// (mpi_queue.hpp) run each model through the same run_queued_model.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"

namespace demdfn {

struct QueuedModel {
  std::string label;  // in progress lines, e.g. "single-crack/single_L30_dip15"
  std::filesystem::path folder;
  Config config;
  double cost = 0.0;  // estimated work (model_cost.hpp): the largest runs first
};

// missing: neither run nor found finished (a study collected before all its shards ended).
enum class ModelOutcome { computed, reused, resumed, stopped, failed, missing };
const char* name_of(ModelOutcome outcome);

struct ModelStatus {
  ModelOutcome outcome = ModelOutcome::computed;
  double seconds = 0.0;  // wall time of this call
  std::string error;     // failed
};

struct QueueOptions {
  int jobs = 0;          // models at once; 0: the number of cores
  bool progress = true;  // a line on stderr per model
  std::function<bool()> stop_requested;
};

// True when `folder` holds a finished run of `config` (its summary.json and an equal config.toml).
bool finished_run(const std::filesystem::path& folder, const Config& config);

// One model with `threads` OpenMP threads (0: the default): reused when finished with the
// same config, resumed from its checkpoint, or run from the start. Never throws: a failure is
// the status's outcome and error.
ModelStatus run_queued_model(const QueuedModel& model, int threads,
                             const std::function<bool()>& stop_requested);

// Runs the models longest first (the order given is kept in the result).
std::vector<ModelStatus> run_model_queue(const std::vector<QueuedModel>& models,
                                         const QueueOptions& options);

// Summed cost of the models.
double total_cost(const std::vector<QueuedModel>& models);

}  // namespace demdfn
