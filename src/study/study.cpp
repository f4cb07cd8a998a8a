#include "study/study.hpp"

#include <fmt/core.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "study/model_cost.hpp"
#include "study/model_queue.hpp"
#include "study/study_report.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The guideline's window for a case's DFN: recommend() on the shipped table for the median
// trace length (none when the table has no single-crack rows).
std::optional<Recommendation> case_guideline(const StudyPlan& plan) {
  const double median = plan.case_input.facts["dfn"]["median_length_m"].get<double>();
  try {
    return recommend_window(shipped_optimal_windows(),
                            {plan.base.packing.radius, median, "single", {}, {}});
  } catch (const Error&) {
    return std::nullopt;
  }
}

// The crack studies' optimal_windows.csv tables, one after the other under one header.
void combine_optimal_tables(const fs::path& out, const std::vector<StudyPlan>& plans) {
  std::string text;
  for (const StudyPlan& p : plans) {
    if (p.kind != StudyKind::single_crack && p.kind != StudyKind::double_crack) continue;
    std::ifstream in(p.dir / "optimal_windows.csv");
    std::string line;
    for (bool first = true; std::getline(in, line); first = false)
      if (!first || text.empty()) text += line + "\n";
  }
  if (!text.empty()) write_text_file(out / "optimal_windows.csv", text);
}

std::vector<QueuedModel> queue_of(const std::vector<StudyPlan>& plans) {
  std::vector<QueuedModel> queue;
  for (const StudyPlan& p : plans)
    for (const StudyModel& m : p.models)
      queue.push_back({fmt::format("{}/{}", name_of(p.kind), m.name), m.folder, m.config,
                       estimated_cost(m.config)});
  return queue;
}

// What the model folders hold, without running anything (the collect pass).
std::vector<ModelStatus> statuses_on_disk(const std::vector<QueuedModel>& queue) {
  std::vector<ModelStatus> status(queue.size());
  for (std::size_t k = 0; k < queue.size(); ++k)
    status[k].outcome = finished_run(queue[k].folder, queue[k].config) ? ModelOutcome::reused
                                                                       : ModelOutcome::missing;
  return status;
}

// The models of one shard, run; the others keep the status `missing`.
std::vector<ModelStatus> run_shard(const std::vector<QueuedModel>& queue, const Shard& shard,
                                   const QueueRunner& runner, StudyRunResult& result) {
  std::vector<double> costs;
  for (const QueuedModel& m : queue) costs.push_back(m.cost);
  const std::vector<int> shard_of = assign_shards(costs, shard.count);
  std::vector<QueuedModel> mine;
  std::vector<std::size_t> where;
  for (std::size_t k = 0; k < queue.size(); ++k)
    if (shard_of[k] == shard.index - 1) {
      mine.push_back(queue[k]);
      where.push_back(k);
    }
  const double all = total_cost(queue);
  result.shard_models = mine.size();
  result.shard_work_fraction = all > 0.0 ? total_cost(mine) / all : 0.0;
  const std::vector<ModelStatus> ran = runner(mine);
  std::vector<ModelStatus> status(queue.size(), ModelStatus{ModelOutcome::missing, 0.0, {}});
  for (std::size_t k = 0; k < where.size(); ++k) status[where[k]] = ran[k];
  return status;
}

// Tables, figures and reports from the model folders: the same for a run and a collect pass.
void write_outputs(const std::vector<StudyPlan>& plans, const std::vector<ModelStatus>& status,
                   const fs::path& out, bool quick, std::chrono::steady_clock::time_point start) {
  std::vector<StudyOutcome> outcomes;
  std::size_t offset = 0;
  for (const StudyPlan& p : plans) {
    StudyOutcome o;
    o.plan = &p;
    const std::vector<ModelStatus> mine(
        status.begin() + static_cast<long>(offset),
        status.begin() + static_cast<long>(offset + p.models.size()));
    offset += p.models.size();
    o.results = collect_results(p, mine);
    o.pooled = pool_realisations(o.results, p.base.measure.tolerance);
    write_study_tables(p, o.results, o.pooled);
    o.figures = write_study_figures(p, o.pooled, 0);
    if (p.kind == StudyKind::case_1 || p.kind == StudyKind::case_2) o.guideline = case_guideline(p);
    o.wall_seconds = seconds_since(start);
    write_study_report(o);
    outcomes.push_back(std::move(o));
  }
  if (plans.size() > 1) {
    combine_optimal_tables(out, plans);
    write_paper_report(out, outcomes, seconds_since(start), quick);
  }
}

}  // namespace

StudyRunResult run_studies(const std::vector<StudyKind>& kinds, const StudySettings& settings,
                           const fs::path& out, const StudyRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const bool several = kinds.size() > 1;
  std::vector<StudyPlan> plans;
  for (StudyKind kind : kinds)
    plans.push_back(plan_study(kind, settings, several ? out / name_of(kind) : out));
  const std::vector<QueuedModel> queue = queue_of(plans);

  QueueRunner runner = options.runner;
  if (!runner)
    runner = [&options](const std::vector<QueuedModel>& models) {
      QueueOptions qo;
      qo.jobs = options.jobs;
      qo.progress = options.progress;
      qo.stop_requested = options.stop_requested;
      return run_model_queue(models, qo);
    };
  if (options.progress && !options.collect)
    fmt::print(stderr, "study {}: {} models{}, {}, into {}\n",
               several ? "paper" : name_of(kinds.front()), queue.size(),
               options.shard
                   ? fmt::format(", shard {}/{}", options.shard->index, options.shard->count)
                   : std::string(),
               options.runner     ? options.runner_label
               : options.jobs > 0 ? fmt::format("{} at a time", options.jobs)
                                  : std::string("one per core at a time"),
               out.string());

  StudyRunResult result;
  result.models = queue.size();
  const std::vector<ModelStatus> status = options.collect ? statuses_on_disk(queue)
                                          : options.shard
                                              ? run_shard(queue, *options.shard, runner, result)
                                              : runner(queue);
  for (std::size_t k = 0; k < status.size(); ++k) {
    result.stopped |= status[k].outcome == ModelOutcome::stopped;
    result.failed += status[k].outcome == ModelOutcome::failed;
    if (options.collect && status[k].outcome == ModelOutcome::missing)
      result.missing.push_back(queue[k].label);
  }
  if (!result.stopped && !options.shard) write_outputs(plans, status, out, settings.quick, start);
  result.wall_seconds = seconds_since(start);
  return result;
}

}  // namespace demdfn
