// A study's results, read back from its model folders (so that models computed by an earlier,
// interrupted invocation count the same as new ones): each model's summary and, per
// measurement stage, its window sweep (error versus R_w/2R, the optimal window); the tables
// written from them; and the statistics the report compares with the paper.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "inversion/error_statistics.hpp"
#include "study/model_queue.hpp"
#include "study/study_plan.hpp"

namespace demdfn {

struct SweepCurve {
  std::string stage;
  std::size_t grid_phases = 1;             // maps per window size and realisation
  std::vector<double> ratios;              // R_w/2R
  std::vector<std::vector<double>> draws;  // per ratio: every map's DFN relative length error
  std::vector<double> errors;              // per ratio: the mean of its draws (the error curve)
  std::vector<double> error_std, error_p10, error_p90;
  std::vector<double> first_differences;                     // of the mean curve
  std::vector<int> cracks, merged, missed, false_positives;  // of the centred grid's map
  // Cost of one map per ratio: windows, member visits (means over the phases), CPU seconds.
  std::vector<double> windows, member_visits, map_cpu_seconds;
  double optimal_tolerance = 0.0, optimal_knee = 0.0;  // R_w/2R by the two criteria (mean curve)
  OptimumInterval tolerance_interval, knee_interval;   // bootstrap over the draws
  bool censored = false;                // the tolerance optimum is the largest ratio swept
  double matrix_value = 0.0;            // at the smallest window
  double error_at(double ratio) const;  // NaN when not swept
  double best_ratio() const;            // R_w/2R of the smallest mean error
  // The mean curve, its spread, first differences and both optima with their intervals,
  // from the draws.
  void summarise(double tolerance);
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
  double measure_cpu_seconds = 0.0;  // the stages' coordination measurements
  bool has_peak = true;              // the stress fell after its highest value (a strength)
  std::string poisson_note;          // why the Poisson ratio is invalid (empty: valid)
  std::vector<SweepCurve> curves;    // one per plan.stage_names entry
  std::size_t realisations = 1;      // packings pooled into these curves
  double length_ratio() const { return model->length / (2.0 * mean_radius); }  // L/2R
};

// Reads every model folder back (collect_results style: the tables and reports of a study are
// computed from its model folders alone).
std::vector<ModelResult> collect_results(const StudyPlan& plan,
                                         const std::vector<ModelStatus>& status);
// One result per model group: the packing realisations of a crack configuration pooled (their
// draws together, the curves summarised again; macro values the mean of the realisations).
// A study with one realisation per configuration returns its results unchanged.
std::vector<ModelResult> pool_realisations(const std::vector<ModelResult>& results,
                                           double tolerance);

// error_curves.csv (one row per model group, stage and window size: the mean, spread and cost),
// error_draws.csv (one row per map), optimal_windows.csv (one row per model group and stage,
// with the optima's intervals) and models.csv (macro results per model) in the study folder.
// `per_model` are collect_results', `pooled` pool_realisations'.
void write_study_tables(const StudyPlan& plan, const std::vector<ModelResult>& per_model,
                        const std::vector<ModelResult>& pooled);

// Statistics of one stage over the available models (optionally one arrangement):
// errors of the windows with R_w/2R < 1 and the optimal windows (tolerance criterion).
struct StageStatistics {
  std::size_t models = 0;
  double error_median = 0.0, error_p90 = 0.0, error_max = 0.0;  // mean curves, R_w/2R < 1
  double optimal_min = 0.0, optimal_max = 0.0, optimal_median = 0.0;
  double interval_min = 0.0, interval_max = 0.0;  // union of the optima's bootstrap intervals
  std::size_t censored = 0;  // models whose tolerance optimum is the largest ratio swept
  double uncensored_min = 0.0, uncensored_max = 0.0;  // optima of the other models (NaN: none)
  double knee_min = 0.0, knee_max = 0.0;
  double error_at_optimal_median = 0.0;  // median over the models
  std::size_t models_merged = 0;         // models whose cracks merge in a window below R_w/2R = 1
  // Beyond R_w/2R = 1: the least-squares slope of each model's mean curve over the ratios >= 1;
  // how many rise (slope above zero by more than twice its standard error), fall (below by
  // as much), and the median slope (error per unit of R_w/2R).
  std::size_t rising = 0, falling = 0;
  double slope_median = 0.0;
};
// Index of `ratio` in `ratios` (0 when absent).
std::size_t index_of(const std::vector<double>& ratios, double ratio);

StageStatistics stage_statistics(const std::vector<ModelResult>& results, std::size_t stage,
                                 const std::string& arrangement = {});
nlohmann::json to_json(const StageStatistics& s);

// The paper's claim that the optimal window follows the crack's projection on the window grid
// (the x axis, with the load along y), tested against the projection across the load: the
// Spearman rank correlations of the models' optima (tolerance criterion) with L |cos dip| / 2R
// (on the grid's x axis) and with L |sin(dip - axis)| / 2R (across the loading axis). With the
// load along y the two are the same; turning the load by 90 degrees separates them.
struct ProjectionTest {
  std::size_t models = 0;
  double loading_axis_deg = 90.0;
  double rho_grid = 0.0, rho_across_load = 0.0;  // NaN with fewer than three models
};
ProjectionTest projection_test(const std::vector<ModelResult>& results, std::size_t stage,
                               double loading_axis_deg, const std::string& arrangement = {});
// L |cos dip| / 2R and L |sin(dip - axis)| / 2R of a model.
double grid_projection(const ModelResult& r);
double projection_across(const ModelResult& r, double loading_axis_deg);

}  // namespace demdfn
