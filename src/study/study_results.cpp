#include "study/study_results.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "io/csv_writer.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool read_json(const fs::path& path, nlohmann::json& out) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    out = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  return true;
}

double number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}

SweepCurve read_curve(const nlohmann::json& j, const std::string& stage) {
  SweepCurve c;
  c.stage = stage;
  for (const auto& p : j.at("points")) {
    c.ratios.push_back(p.at("ratio").get<double>());
    c.errors.push_back(number(p, "dfn_relative_length_error"));
    c.cracks.push_back(static_cast<int>(p.at("cracks").size()));
    c.merged.push_back(static_cast<int>(p.at("merged_cracks").size()));
    c.missed.push_back(static_cast<int>(p.at("missed_fracture_ids").size()));
    c.false_positives.push_back(static_cast<int>(p.at("false_positive_cracks").size()));
  }
  for (const auto& d : j.at("first_differences"))
    c.first_differences.push_back(d.is_number() ? d.get<double>() : kNaN);
  c.optimal_tolerance = number(j, "optimal_ratio_tolerance");
  c.optimal_knee = number(j, "optimal_ratio_knee");
  c.matrix_value = j.at("points").empty() ? kNaN : number(j.at("points")[0], "matrix_value");
  return c;
}

ModelResult read_model(const StudyModel& m, const ModelStatus& status,
                       const std::vector<std::string>& stages) {
  ModelResult r;
  r.model = &m;
  r.status = status;
  nlohmann::json s;
  if (!read_json(m.folder / "summary.json", s)) {
    r.missing = "summary.json";
    return r;
  }
  r.mean_radius = number(s, "mean_radius_m");
  r.wall_seconds = number(s, "wall_seconds");
  r.peak_stress = number(s, "peak_stress_pa");
  r.youngs_modulus = number(s, "youngs_modulus_pa");
  r.poisson_ratio = number(s, "poisson_ratio");
  r.strain_at_peak = number(s, "strain_at_peak");
  r.tensile_strength = number(s, "tensile_strength_pa");
  if (s.contains("test")) r.force_mismatch = number(s["test"], "max_force_mismatch_before_peak");
  r.particles = s.value("particles", 0L);
  r.removed_links = s.value("removed_links", 0L);
  r.joint_particles = s.value("joint_particles", 0L);
  r.cracks = s.contains("cracks") ? s["cracks"].value("total", 0L) : 0L;
  for (const std::string& stage : stages) {
    nlohmann::json j;
    if (!read_json(m.folder / "stages" / stage / "window_sweep.json", j)) {
      r.missing = fmt::format("stages/{}/window_sweep.json", stage);
      return r;
    }
    r.curves.push_back(read_curve(j, stage));
  }
  r.available = true;
  return r;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(pos);
  if (k + 1 >= v.size()) return v.back();
  return v[k] + (pos - static_cast<double>(k)) * (v[k + 1] - v[k]);
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

double SweepCurve::error_at(double ratio) const {
  for (std::size_t k = 0; k < ratios.size(); ++k)
    if (std::abs(ratios[k] - ratio) < 1e-9) return errors[k];
  return kNaN;
}

double SweepCurve::best_ratio() const {
  double best = kNaN, lowest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < ratios.size(); ++k)
    if (std::isfinite(errors[k]) && errors[k] < lowest) {
      lowest = errors[k];
      best = ratios[k];
    }
  return best;
}

std::vector<ModelResult> collect_results(const StudyPlan& plan,
                                         const std::vector<ModelStatus>& status) {
  std::vector<ModelResult> results;
  for (std::size_t k = 0; k < plan.models.size(); ++k)
    results.push_back(read_model(plan.models[k], k < status.size() ? status[k] : ModelStatus{},
                                 plan.stage_names));
  return results;
}

void write_study_tables(const StudyPlan& plan, const std::vector<ModelResult>& results) {
  CsvWriter curves(
      plan.dir / "error_curves.csv",
      {"model", "arrangement", "length_m", "dip_deg", "L_over_2R", "stage", "ratio", "radius_m",
       "dfn_error", "first_difference", "cracks", "merged", "missed", "false_positives"});
  CsvWriter optimal(
      plan.dir / "optimal_windows.csv",
      {"model", "arrangement", "length_m", "dip_deg", "radius_m", "L_over_2R", "stage",
       "optimal_ratio", "optimal_ratio_knee", "error_smallest", "error_at_optimal"});
  CsvWriter models(plan.dir / "models.csv",
                   {"model", "arrangement", "length_m", "dip_deg", "outcome", "available",
                    "particles", "removed_links", "joint_particles", "bond_breaks",
                    "youngs_modulus_pa", "poisson_ratio", "peak_stress_pa", "strain_at_peak",
                    "tensile_strength_pa", "force_mismatch_before_peak", "wall_seconds"});
  for (const ModelResult& r : results) {
    const StudyModel& m = *r.model;
    models.row(m.name, m.arrangement, m.length, m.dip_deg, name_of(r.status.outcome),
               r.available ? 1 : 0, r.particles, r.removed_links, r.joint_particles, r.cracks,
               r.youngs_modulus, r.poisson_ratio, r.peak_stress, r.strain_at_peak,
               r.tensile_strength, r.force_mismatch, r.wall_seconds);
    if (!r.available) continue;
    for (const SweepCurve& c : r.curves) {
      for (std::size_t k = 0; k < c.ratios.size(); ++k)
        curves.row(m.name, m.arrangement, m.length, m.dip_deg, r.length_ratio(), c.stage,
                   c.ratios[k], 2.0 * r.mean_radius * c.ratios[k], c.errors[k],
                   k < c.first_differences.size() ? c.first_differences[k] : kNaN, c.cracks[k],
                   c.merged[k], c.missed[k], c.false_positives[k]);
      optimal.row(m.name, m.arrangement, m.length, m.dip_deg, r.mean_radius, r.length_ratio(),
                  c.stage, c.optimal_tolerance, c.optimal_knee, c.errors.front(),
                  c.error_at(c.optimal_tolerance));
    }
  }
  curves.close();
  optimal.close();
  models.close();
}

StageStatistics stage_statistics(const std::vector<ModelResult>& results, std::size_t stage,
                                 const std::string& arrangement) {
  StageStatistics s;
  std::vector<double> errors, optimal, knee;
  for (const ModelResult& r : results) {
    if (!r.available || stage >= r.curves.size()) continue;
    if (!arrangement.empty() && r.model->arrangement != arrangement) continue;
    ++s.models;
    const SweepCurve& c = r.curves[stage];
    bool merged = false;
    for (std::size_t k = 0; k < c.ratios.size(); ++k) {
      if (c.ratios[k] >= 1.0 - 1e-9) continue;
      if (std::isfinite(c.errors[k])) errors.push_back(c.errors[k]);
      merged |= c.merged[k] > 0;
    }
    s.models_merged += merged;
    optimal.push_back(c.optimal_tolerance);
    knee.push_back(c.optimal_knee);
  }
  s.error_median = quantile(errors, 0.5);
  s.error_p90 = quantile(errors, 0.9);
  s.error_max = quantile(errors, 1.0);
  s.optimal_min = quantile(optimal, 0.0);
  s.optimal_max = quantile(optimal, 1.0);
  s.optimal_median = quantile(optimal, 0.5);
  s.knee_min = quantile(knee, 0.0);
  s.knee_max = quantile(knee, 1.0);
  return s;
}

nlohmann::json to_json(const StageStatistics& s) {
  return {{"models", s.models},
          {"error_below_1_median", finite_or_null(s.error_median)},
          {"error_below_1_p90", finite_or_null(s.error_p90)},
          {"error_below_1_max", finite_or_null(s.error_max)},
          {"optimal_ratio_min", finite_or_null(s.optimal_min)},
          {"optimal_ratio_max", finite_or_null(s.optimal_max)},
          {"optimal_ratio_median", finite_or_null(s.optimal_median)},
          {"knee_ratio_min", finite_or_null(s.knee_min)},
          {"knee_ratio_max", finite_or_null(s.knee_max)},
          {"models_with_merged_cracks_below_1", s.models_merged}};
}

}  // namespace demdfn
