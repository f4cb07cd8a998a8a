// A study's REPORT.md (its figures, and its results beside those Xu et al. 2021 report, with
// a plain statement where they differ) and summary.json (the headline numbers).
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/recommendation.hpp"
#include "study/study_figures.hpp"
#include "study/study_results.hpp"

namespace demdfn {

struct StudyOutcome {
  const StudyPlan* plan = nullptr;
  std::vector<ModelResult> results;  // per model
  std::vector<ModelResult> pooled;   // per crack configuration (realisations pooled)
  std::vector<StudyFigure> figures;
  std::optional<Recommendation> guideline;  // case studies: the window recommend() gives
  double wall_seconds = 0.0;
  nlohmann::json summary;  // filled by write_study_report
};

// Writes REPORT.md and summary.json in the study folder; fills outcome.summary.
void write_study_report(StudyOutcome& outcome);

// `demdfn study paper`: REPORT.md and summary.json in `dir` over the four studies.
void write_paper_report(const std::filesystem::path& dir, const std::vector<StudyOutcome>& studies,
                        double wall_seconds, bool quick);

}  // namespace demdfn
