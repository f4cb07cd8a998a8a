// A study's results, read back from its model folders (so that models computed by an earlier,
// interrupted invocation count the same as new ones): each model's summary and, per
// measurement stage, its window sweep (error versus R_w/2R, the optimal window); the tables
// written from them; and the statistics the report compares with the paper.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/model_queue.hpp"
#include "study/study_plan.hpp"

namespace demdfn {

struct SweepCurve {
  std::string stage;
  std::vector<double> ratios, errors;  // DFN relative length error per R_w/2R
  std::vector<double> first_differences;
  std::vector<int> cracks, merged, missed, false_positives;
  double optimal_tolerance = 0.0, optimal_knee = 0.0;  // R_w/2R by the two criteria
  double matrix_value = 0.0;                           // at the smallest window
  double error_at(double ratio) const;                 // NaN when not swept
  double best_ratio() const;                           // R_w/2R of the smallest error
};

struct ModelResult {
  const StudyModel* model = nullptr;
  ModelStatus status;
  bool available = false;  // its summary and every stage's sweep were read
  std::string missing;     // what could not be read
  double mean_radius = 0.0, wall_seconds = 0.0;
  double peak_stress = 0.0, youngs_modulus = 0.0, poisson_ratio = 0.0, strain_at_peak = 0.0;
  double force_mismatch = 0.0, tensile_strength = 0.0;
  long particles = 0, removed_links = 0, joint_particles = 0, cracks = 0;
  std::vector<SweepCurve> curves;  // one per plan.stage_names entry
  double length_ratio() const { return model->length / (2.0 * mean_radius); }  // L/2R
};

std::vector<ModelResult> collect_results(const StudyPlan& plan,
                                         const std::vector<ModelStatus>& status);

// error_curves.csv (one row per model, stage and window size), optimal_windows.csv (one row
// per model and stage) and models.csv (macro results per model) in the study folder.
void write_study_tables(const StudyPlan& plan, const std::vector<ModelResult>& results);

// Statistics of one stage over the available models (optionally one arrangement):
// errors of the windows with R_w/2R < 1 and the optimal windows (tolerance criterion).
struct StageStatistics {
  std::size_t models = 0;
  double error_median = 0.0, error_p90 = 0.0, error_max = 0.0;  // over R_w/2R < 1
  double optimal_min = 0.0, optimal_max = 0.0, optimal_median = 0.0;
  double knee_min = 0.0, knee_max = 0.0;
  std::size_t models_merged = 0;  // models whose cracks merge in a window below R_w/2R = 1
};
StageStatistics stage_statistics(const std::vector<ModelResult>& results, std::size_t stage,
                                 const std::string& arrangement = {});
nlohmann::json to_json(const StageStatistics& s);

}  // namespace demdfn
