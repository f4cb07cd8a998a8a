// `demdfn study`: plans the chosen studies (study_plan.hpp), runs all their models in one
// queue (model_queue.hpp, both cores busy), then writes each study's tables, figures, REPORT.md
// and summary.json; `paper` (all four) also writes a combined report and optimal-window table.
// A rerun reuses the finished models and resumes the interrupted ones. docs/studies.md.
#pragma once
#include <filesystem>
#include <functional>
#include <vector>

#include "study/study_plan.hpp"

namespace demdfn {

struct StudyRunOptions {
  int jobs = 0;  // models at once; 0: the number of cores
  bool progress = true;
  std::function<bool()> stop_requested;
};

struct StudyRunResult {
  bool stopped = false;  // interrupted: rerun the same command to continue
  std::size_t models = 0, failed = 0;
  double wall_seconds = 0.0;
};

// One study into `out`, or several (paper) into out/<study name>/ with a combined report.
StudyRunResult run_studies(const std::vector<StudyKind>& kinds, const StudySettings& settings,
                           const std::filesystem::path& out, const StudyRunOptions& options);

}  // namespace demdfn
