// `demdfn study`: plans the chosen studies (study_plan.hpp), runs all their models in one
// queue (model_queue.hpp, both cores busy; or the ranks of an MPI job, mpi_queue.hpp), then
// writes each study's tables, figures, REPORT.md and summary.json; `paper` (all four) also
// writes a combined report and optimal-window table. A rerun reuses the finished models and
// resumes the interrupted ones. For job arrays, a shard runs its share of the models only,
// and a collect pass writes the outputs from the model folders through the same code as a
// full run. docs/studies.md.
#pragma once
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/model_queue.hpp"
#include "study/queue_schedule.hpp"
#include "study/study_plan.hpp"

namespace demdfn {

// Runs a queue of models and returns their statuses in the queue's order.
using QueueRunner = std::function<std::vector<ModelStatus>(const std::vector<QueuedModel>&)>;

struct StudyRunOptions {
  int jobs = 0;  // models at once; 0: the number of cores
  bool progress = true;
  std::function<bool()> stop_requested;
  QueueRunner runner;          // empty: the local queue (jobs, progress, stop_requested)
  std::string runner_label;    // how `runner` runs them, for the progress, e.g. "on 8 MPI ranks"
  std::optional<Shard> shard;  // run this shard's models only; no tables or reports
  bool collect = false;        // run nothing: the outputs from the model folders
};

struct StudyRunResult {
  bool stopped = false;  // interrupted: rerun the same command to continue
  std::size_t models = 0, failed = 0;
  std::vector<std::string> missing;  // collect: models without a finished run
  std::size_t shard_models = 0;      // shard: its models and share of the estimated work
  double shard_work_fraction = 0.0;
  double wall_seconds = 0.0;
};

// One study into `out`, or several (paper) into out/<study name>/ with a combined report.
StudyRunResult run_studies(const std::vector<StudyKind>& kinds, const StudySettings& settings,
                           const std::filesystem::path& out, const StudyRunOptions& options);

}  // namespace demdfn
