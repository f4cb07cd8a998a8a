#include "study/model_queue.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <numeric>
#include <thread>

#include "config/config_parser.hpp"
#include "core/error.hpp"
#include "job/run_job.hpp"
#include "study/queue_progress.hpp"
#include "study/queue_schedule.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCheckpoint = "checkpoint.bin";

bool same_config(const fs::path& folder, const Config& config) {
  const fs::path path = folder / "config.toml";
  if (!fs::exists(path)) return false;
  try {
    return load_config_file(path.string()) == config;
  } catch (const Error&) {
    return false;  // an unreadable or outdated config: run again
  }
}

}  // namespace

const char* name_of(ModelOutcome outcome) {
  switch (outcome) {
    case ModelOutcome::computed:
      return "computed";
    case ModelOutcome::reused:
      return "already done";
    case ModelOutcome::resumed:
      return "resumed";
    case ModelOutcome::stopped:
      return "stopped";
    case ModelOutcome::failed:
      return "FAILED";
    case ModelOutcome::missing:
      return "missing";
  }
  return "?";
}

bool finished_run(const fs::path& folder, const Config& config) {
  return fs::exists(folder / "summary.json") && same_config(folder, config);
}

ModelStatus run_queued_model(const QueuedModel& m, int threads,
                             const std::function<bool()>& stop_requested) {
  const auto start = std::chrono::steady_clock::now();
  ModelStatus status;
  RunJobOptions run;
  run.out = m.folder;
  run.threads = threads;
  run.progress = false;
  run.stop_requested = stop_requested;
  try {
    if (finished_run(m.folder, m.config)) {
      status.outcome = ModelOutcome::reused;
    } else {
      const bool resume = fs::exists(m.folder / kCheckpoint) && same_config(m.folder, m.config);
      RunJobResult r;
      if (resume) {
        try {
          r = resume_job(m.folder, run);
        } catch (const Error&) {
          r = run_job(m.config, run);  // a checkpoint that cannot be used: start again
        }
      } else {
        r = run_job(m.config, run);
      }
      status.outcome = r.status == RunJobStatus::stopped ? ModelOutcome::stopped
                       : resume                          ? ModelOutcome::resumed
                                                         : ModelOutcome::computed;
    }
  } catch (const std::exception& e) {
    status.outcome = ModelOutcome::failed;
    status.error = e.what();
  }
  status.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return status;
}

double total_cost(const std::vector<QueuedModel>& models) {
  return std::accumulate(models.begin(), models.end(), 0.0,
                         [](double sum, const QueuedModel& m) { return sum + m.cost; });
}

std::vector<ModelStatus> run_model_queue(const std::vector<QueuedModel>& models,
                                         const QueueOptions& options) {
  std::vector<double> costs;
  for (const QueuedModel& m : models) costs.push_back(m.cost);
  const std::vector<std::size_t> order = longest_first(costs);

  const int cores = std::max(1, omp_get_num_procs());
  const int jobs = std::clamp(options.jobs > 0 ? options.jobs : cores, 1,
                              std::max<int>(1, static_cast<int>(models.size())));
  const int threads = jobs > 1 ? 1 : 0;  // one model at a time: all cores on it
  std::vector<ModelStatus> result(models.size());
  std::atomic<std::size_t> next{0};
  QueueProgress progress(models.size(), total_cost(models), jobs, options.progress);

  const auto worker = [&]() {
    for (;;) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= order.size()) return;
      const std::size_t k = order[slot];
      if (options.stop_requested && options.stop_requested()) {
        result[k].outcome = ModelOutcome::stopped;
        continue;
      }
      result[k] = run_queued_model(models[k], threads, options.stop_requested);
      progress.ended(models[k].label, models[k].cost, result[k]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  progress.finish();
  return result;
}

}  // namespace demdfn
