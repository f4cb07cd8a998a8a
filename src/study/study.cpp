#include "study/study.hpp"

#include <fmt/core.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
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

}  // namespace

StudyRunResult run_studies(const std::vector<StudyKind>& kinds, const StudySettings& settings,
                           const fs::path& out, const StudyRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const bool several = kinds.size() > 1;
  std::vector<StudyPlan> plans;
  for (StudyKind kind : kinds)
    plans.push_back(plan_study(kind, settings, several ? out / name_of(kind) : out));

  std::vector<QueuedModel> queue;
  for (const StudyPlan& p : plans)
    for (const StudyModel& m : p.models)
      queue.push_back({fmt::format("{}/{}", name_of(p.kind), m.name), m.folder, m.config});
  if (options.progress)
    fmt::print(stderr, "study {}: {} models, {} at a time, into {}\n",
               several ? "paper" : name_of(kinds.front()), queue.size(),
               options.jobs > 0 ? fmt::format("{}", options.jobs) : std::string("one per core"),
               out.string());
  QueueOptions qo;
  qo.jobs = options.jobs;
  qo.progress = options.progress;
  qo.stop_requested = options.stop_requested;
  const std::vector<ModelStatus> status = run_model_queue(queue, qo);

  StudyRunResult result;
  result.models = queue.size();
  for (const ModelStatus& s : status) {
    result.stopped |= s.outcome == ModelOutcome::stopped;
    result.failed += s.outcome == ModelOutcome::failed;
  }
  result.wall_seconds = seconds_since(start);
  if (result.stopped) return result;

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
    o.wall_seconds = result.wall_seconds;
    write_study_report(o);
    outcomes.push_back(std::move(o));
  }
  result.wall_seconds = seconds_since(start);
  if (several) {
    combine_optimal_tables(out, plans);
    write_paper_report(out, outcomes, result.wall_seconds, settings.quick);
  }
  return result;
}

}  // namespace demdfn
