// Runs a study's models: several at once (one thread each; models are independent, so each
// stays bit-identical to a single run), skipping those already finished with the same
// configuration and resuming those interrupted (their checkpoints). A progress line is
// printed as each model ends. A model that fails is reported and the others go on.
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
};

enum class ModelOutcome { computed, reused, resumed, stopped, failed };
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

// Runs the models longest first by estimated_cost (study/model_cost.hpp), so that no core
// idles at the end; the order given is kept in the result.
std::vector<ModelStatus> run_model_queue(const std::vector<QueuedModel>& models,
                                         const QueueOptions& options);

}  // namespace demdfn
