#include "study/study_results.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>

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

SweepCurve read_curve(const nlohmann::json& j, const std::string& stage, double tolerance) {
  SweepCurve c;
  c.stage = stage;
  c.grid_phases = j.value("grid_phases", std::size_t{1});
  for (const auto& p : j.at("points")) {
    c.ratios.push_back(p.at("ratio").get<double>());
    std::vector<double> draws;
    if (p.contains("draws")) {
      for (const auto& d : p.at("draws")) draws.push_back(number(d, "dfn_relative_length_error"));
    } else {  // a sweep of one grid (earlier versions)
      draws.push_back(number(p, "dfn_relative_length_error"));
    }
    c.draws.push_back(std::move(draws));
    c.cracks.push_back(static_cast<int>(p.at("cracks").size()));
    c.merged.push_back(static_cast<int>(p.at("merged_cracks").size()));
    c.missed.push_back(static_cast<int>(p.at("missed_fracture_ids").size()));
    c.false_positives.push_back(static_cast<int>(p.at("false_positive_cracks").size()));
    const nlohmann::json cost = p.value("cost", nlohmann::json::object());
    c.windows.push_back(cost.contains("mean_windows") ? number(cost, "mean_windows")
                                                      : number(p, "windows"));
    c.member_visits.push_back(number(cost, "mean_member_visits"));
    c.map_cpu_seconds.push_back(number(cost, "map_cpu_seconds"));
  }
  c.matrix_value = j.at("points").empty() ? kNaN : number(j.at("points")[0], "matrix_value");
  c.summarise(tolerance);
  return c;
}

ModelResult read_model(const StudyModel& m, const ModelStatus& status,
                       const std::vector<std::string>& stages, double tolerance) {
  ModelResult r;
  r.model = &m;
  r.status = status;
  if (status.outcome == ModelOutcome::missing) {  // a folder of another config is not its result
    r.missing = "a finished run of its config.toml";
    return r;
  }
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
  if (s.contains("test")) r.has_peak = s["test"].value("peak_reached", true);
  if (s.contains("test") && s["test"].contains("poisson_ratio_note"))
    r.poisson_note = s["test"]["poisson_ratio_note"].get<std::string>();
  for (const std::string& stage : stages) {
    nlohmann::json j, st;
    if (!read_json(m.folder / "stages" / stage / "window_sweep.json", j)) {
      r.missing = fmt::format("stages/{}/window_sweep.json", stage);
      return r;
    }
    r.curves.push_back(read_curve(j, stage, tolerance));
    if (read_json(m.folder / "stages" / stage / "stage.json", st))
      r.measure_cpu_seconds += st.value("measure_cpu_seconds", 0.0);
  }
  r.available = true;
  return r;
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

void SweepCurve::summarise(double tolerance) {
  errors.clear();
  error_std.clear();
  error_p10.clear();
  error_p90.clear();
  for (const std::vector<double>& d : draws) {
    const ErrorStatistics e = error_statistics(d);
    errors.push_back(e.count ? e.mean : kNaN);
    error_std.push_back(e.std);
    error_p10.push_back(e.p10);
    error_p90.push_back(e.p90);
  }
  const OptimumWithInterval o = optimum_with_interval(ratios, draws, tolerance);
  first_differences = o.mean_curve.first_differences;
  optimal_tolerance = ratios[o.mean_curve.tolerance_index];
  optimal_knee = ratios[o.mean_curve.knee_index];
  tolerance_interval = o.tolerance;
  knee_interval = o.knee;
  censored = o.censored;
}

std::size_t index_of(const std::vector<double>& ratios, double ratio) {
  for (std::size_t k = 0; k < ratios.size(); ++k)
    if (std::abs(ratios[k] - ratio) < 1e-9) return k;
  return 0;
}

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
                                 plan.stage_names, plan.base.measure.tolerance));
  return results;
}

std::vector<ModelResult> pool_realisations(const std::vector<ModelResult>& results,
                                           double tolerance) {
  std::vector<ModelResult> out;
  std::vector<std::size_t> members;  // per output entry: realisations pooled so far
  for (const ModelResult& r : results) {
    const auto it = std::find_if(out.begin(), out.end(), [&](const ModelResult& o) {
      return o.model->group == r.model->group;
    });
    if (it == out.end()) {
      out.push_back(r);
      members.push_back(r.available ? 1 : 0);
      continue;
    }
    ModelResult& g = *it;
    std::size_t& n = members[static_cast<std::size_t>(it - out.begin())];
    if (!r.available) continue;
    if (!g.available) {
      g = r;
      n = 1;
      continue;
    }
    const auto mean_in = [&](double& into, double v) {
      into = (into * static_cast<double>(n) + v) / static_cast<double>(n + 1);
    };
    for (double ModelResult::*field :
         {&ModelResult::mean_radius, &ModelResult::peak_stress, &ModelResult::youngs_modulus,
          &ModelResult::poisson_ratio, &ModelResult::strain_at_peak, &ModelResult::force_mismatch,
          &ModelResult::tensile_strength})
      mean_in(g.*field, r.*field);
    g.wall_seconds += r.wall_seconds;
    g.measure_cpu_seconds += r.measure_cpu_seconds;
    g.has_peak = g.has_peak && r.has_peak;
    for (std::size_t st = 0; st < g.curves.size() && st < r.curves.size(); ++st)
      for (std::size_t k = 0; k < g.curves[st].draws.size() && k < r.curves[st].draws.size(); ++k)
        g.curves[st].draws[k].insert(g.curves[st].draws[k].end(), r.curves[st].draws[k].begin(),
                                     r.curves[st].draws[k].end());
    ++n;
    g.realisations = n;
  }
  for (ModelResult& g : out)
    if (g.available && g.realisations > 1)
      for (SweepCurve& c : g.curves) c.summarise(tolerance);
  return out;
}

void write_study_tables(const StudyPlan& plan, const std::vector<ModelResult>& per_model,
                        const std::vector<ModelResult>& pooled) {
  CsvWriter curves(
      plan.dir / "error_curves.csv",
      {"model",          "arrangement",   "length_m",      "dip_deg",         "L_over_2R",
       "stage",          "ratio",         "radius_m",      "dfn_error",       "first_difference",
       "cracks",         "merged",        "missed",        "false_positives", "draws",
       "dfn_error_std",  "dfn_error_p10", "dfn_error_p90", "windows",         "member_visits",
       "map_cpu_seconds"});
  CsvWriter draws(plan.dir / "error_draws.csv", {"model", "realisation", "arrangement", "length_m",
                                                 "dip_deg", "stage", "ratio", "draw", "dfn_error"});
  CsvWriter optimal(
      plan.dir / "optimal_windows.csv",
      {"model", "arrangement", "length_m", "dip_deg", "radius_m", "L_over_2R", "stage",
       "optimal_ratio", "optimal_ratio_knee", "error_smallest", "error_at_optimal",
       "optimal_ratio_lo", "optimal_ratio_hi", "optimal_ratio_knee_lo", "optimal_ratio_knee_hi",
       "optimal_censored", "draws", "windows_at_optimal", "member_visits_at_optimal"});
  CsvWriter models(
      plan.dir / "models.csv",
      {"model", "arrangement", "length_m", "dip_deg", "outcome", "available", "particles",
       "removed_links", "joint_particles", "bond_breaks", "youngs_modulus_pa", "poisson_ratio",
       "peak_stress_pa", "strain_at_peak", "tensile_strength_pa", "force_mismatch_before_peak",
       "wall_seconds", "measure_cpu_seconds"});
  for (const ModelResult& r : per_model) {
    const StudyModel& m = *r.model;
    models.row(m.name, m.arrangement, m.length, m.dip_deg, name_of(r.status.outcome),
               r.available ? 1 : 0, r.particles, r.removed_links, r.joint_particles, r.cracks,
               r.youngs_modulus, r.poisson_ratio, r.peak_stress, r.strain_at_peak,
               r.tensile_strength, r.force_mismatch, r.wall_seconds, r.measure_cpu_seconds);
    if (!r.available) continue;
    for (const SweepCurve& c : r.curves)
      for (std::size_t k = 0; k < c.ratios.size(); ++k)
        for (std::size_t d = 0; d < c.draws[k].size(); ++d)
          draws.row(m.group, m.realisation, m.arrangement, m.length, m.dip_deg, c.stage,
                    c.ratios[k], d, c.draws[k][d]);
  }
  for (const ModelResult& r : pooled) {
    if (!r.available) continue;
    const StudyModel& m = *r.model;
    for (const SweepCurve& c : r.curves) {
      for (std::size_t k = 0; k < c.ratios.size(); ++k)
        curves.row(m.group, m.arrangement, m.length, m.dip_deg, r.length_ratio(), c.stage,
                   c.ratios[k], 2.0 * r.mean_radius * c.ratios[k], c.errors[k],
                   k < c.first_differences.size() ? c.first_differences[k] : kNaN, c.cracks[k],
                   c.merged[k], c.missed[k], c.false_positives[k], c.draws[k].size(),
                   c.error_std[k], c.error_p10[k], c.error_p90[k], c.windows[k], c.member_visits[k],
                   c.map_cpu_seconds[k]);
      const std::size_t at = index_of(c.ratios, c.optimal_tolerance);
      optimal.row(m.group, m.arrangement, m.length, m.dip_deg, r.mean_radius, r.length_ratio(),
                  c.stage, c.optimal_tolerance, c.optimal_knee, c.errors.front(),
                  c.error_at(c.optimal_tolerance), c.tolerance_interval.lo, c.tolerance_interval.hi,
                  c.knee_interval.lo, c.knee_interval.hi, c.censored ? 1 : 0, c.draws[at].size(),
                  c.windows[at], c.member_visits[at]);
    }
  }
  curves.close();
  draws.close();
  optimal.close();
  models.close();
}

namespace {

// Least-squares slope of y(x) over x >= from and its standard error (NaN with fewer than three
// finite points).
std::pair<double, double> slope_beyond(const std::vector<double>& x, const std::vector<double>& y,
                                       double from) {
  std::vector<double> xs, ys;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k] >= from - 1e-9 && std::isfinite(y[k])) xs.push_back(x[k]), ys.push_back(y[k]);
  const std::size_t n = xs.size();
  if (n < 3) return {kNaN, kNaN};
  const double count = static_cast<double>(n);
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < n; ++k) mx += xs[k] / count, my += ys[k] / count;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    sxx += (xs[k] - mx) * (xs[k] - mx), sxy += (xs[k] - mx) * (ys[k] - my);
  const double b = sxy / sxx;
  double ss = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = ys[k] - my - b * (xs[k] - mx);
    ss += r * r;
  }
  return {b, std::sqrt(ss / (count - 2.0) / sxx)};
}

}  // namespace

StageStatistics stage_statistics(const std::vector<ModelResult>& results, std::size_t stage,
                                 const std::string& arrangement) {
  StageStatistics s;
  std::vector<double> errors, optimal, knee, at_optimal, lo, hi, slopes, uncensored;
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
    at_optimal.push_back(c.error_at(c.optimal_tolerance));
    lo.push_back(c.tolerance_interval.lo);
    hi.push_back(c.tolerance_interval.hi);
    s.censored += c.censored;
    if (!c.censored) uncensored.push_back(c.optimal_tolerance);
    const auto [b, se] = slope_beyond(c.ratios, c.errors, 1.0);
    if (std::isfinite(b)) {
      slopes.push_back(b);
      s.rising += b > 2.0 * se;
      s.falling += b < -2.0 * se;
    }
  }
  s.error_median = quantile(errors, 0.5);
  s.error_p90 = quantile(errors, 0.9);
  s.error_max = quantile(errors, 1.0);
  s.optimal_min = quantile(optimal, 0.0);
  s.optimal_max = quantile(optimal, 1.0);
  s.optimal_median = quantile(optimal, 0.5);
  s.uncensored_min = quantile(uncensored, 0.0);
  s.uncensored_max = quantile(uncensored, 1.0);
  s.interval_min = quantile(lo, 0.0);
  s.interval_max = quantile(hi, 1.0);
  s.knee_min = quantile(knee, 0.0);
  s.knee_max = quantile(knee, 1.0);
  s.error_at_optimal_median = quantile(at_optimal, 0.5);
  s.slope_median = quantile(slopes, 0.5);
  return s;
}

namespace {

// Ranks with ties averaged.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t k = 0; k < order.size();) {
    std::size_t e = k;
    while (e + 1 < order.size() && v[order[e + 1]] == v[order[k]]) ++e;
    for (std::size_t q = k; q <= e; ++q) r[order[q]] = 0.5 * static_cast<double>(k + e);
    k = e + 1;
  }
  return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 3) return kNaN;
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), mean = 0.5 * (n - 1.0);
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t k = 0; k < ra.size(); ++k) {
    sab += (ra[k] - mean) * (rb[k] - mean);
    saa += (ra[k] - mean) * (ra[k] - mean);
    sbb += (rb[k] - mean) * (rb[k] - mean);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : kNaN;
}

}  // namespace

double grid_projection(const ModelResult& r) {
  return r.length_ratio() * std::abs(std::cos(r.model->dip_deg * std::numbers::pi / 180.0));
}

double projection_across(const ModelResult& r, double loading_axis_deg) {
  return r.length_ratio() *
         std::abs(std::sin((r.model->dip_deg - loading_axis_deg) * std::numbers::pi / 180.0));
}

ProjectionTest projection_test(const std::vector<ModelResult>& results, std::size_t stage,
                               double loading_axis_deg, const std::string& arrangement) {
  ProjectionTest t;
  t.loading_axis_deg = loading_axis_deg;
  std::vector<double> optimum, grid, across;
  for (const ModelResult& r : results) {
    if (!r.available || stage >= r.curves.size()) continue;
    if (!arrangement.empty() && r.model->arrangement != arrangement) continue;
    optimum.push_back(r.curves[stage].optimal_tolerance);
    grid.push_back(grid_projection(r));
    across.push_back(projection_across(r, loading_axis_deg));
  }
  t.models = optimum.size();
  t.rho_grid = spearman(optimum, grid);
  t.rho_across_load = spearman(optimum, across);
  return t;
}

nlohmann::json to_json(const StageStatistics& s) {
  return {{"models", s.models},
          {"error_below_1_median", finite_or_null(s.error_median)},
          {"error_below_1_p90", finite_or_null(s.error_p90)},
          {"error_below_1_max", finite_or_null(s.error_max)},
          {"optimal_ratio_min", finite_or_null(s.optimal_min)},
          {"optimal_ratio_max", finite_or_null(s.optimal_max)},
          {"optimal_ratio_median", finite_or_null(s.optimal_median)},
          {"optimal_interval_min", finite_or_null(s.interval_min)},
          {"optimal_interval_max", finite_or_null(s.interval_max)},
          {"optimal_censored_models", s.censored},
          {"error_at_optimal_median", finite_or_null(s.error_at_optimal_median)},
          {"models_rising_beyond_1", s.rising},
          {"models_falling_beyond_1", s.falling},
          {"slope_beyond_1_median", finite_or_null(s.slope_median)},
          {"knee_ratio_min", finite_or_null(s.knee_min)},
          {"knee_ratio_max", finite_or_null(s.knee_max)},
          {"models_with_merged_cracks_below_1", s.models_merged}};
}

}  // namespace demdfn
