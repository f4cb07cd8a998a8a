#include "output/sweep_outputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "io/csv_writer.hpp"
#include "plot/line_plot.hpp"

namespace demdfn {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

void write_sweep_csv(const std::filesystem::path& path, const SweepResult& sweep) {
  CsvWriter csv(path, {"ratio",
                       "radius_m",
                       "windows",
                       "cracked",
                       "cracks",
                       "merged",
                       "missed",
                       "false_positives",
                       "dfn_error",
                       "mean_crack_error",
                       "first_difference",
                       "mauldon_windows",
                       "mauldon_n",
                       "mauldon_m",
                       "mauldon_mean_length_m",
                       "mauldon_p21",
                       "mauldon_p20",
                       "draws",
                       "dfn_error_std",
                       "dfn_error_p10",
                       "dfn_error_p90",
                       "mean_windows",
                       "mean_member_visits",
                       "map_cpu_seconds"});
  for (std::size_t k = 0; k < sweep.points.size(); ++k) {
    const SweepPoint& p = sweep.points[k];
    const InversionResult& r = p.inversion.result;
    const ErrorStatistics& e = p.statistics;
    csv.row(p.ratio, p.radius, p.windows, p.cracked, r.cracks.size(), r.merged_ids.size(),
            r.missed_ids.size(), r.false_positives.size(), p.error, r.mean_crack_error,
            k < sweep.optimal.first_differences.size() ? sweep.optimal.first_differences[k] : kNaN,
            p.mauldon_windows, p.mauldon_n, p.mauldon_m, p.mauldon_mean_length, p.mauldon_p21,
            p.mauldon_p20, p.draws.size(), e.std, e.p10, e.p90, p.mean_windows,
            p.mean_member_visits, p.map_cpu_seconds);
  }
  csv.close();
}

void write_sweep_draws_csv(const std::filesystem::path& path, const SweepResult& sweep) {
  CsvWriter csv(path,
                {"ratio", "draw", "phase_x", "phase_y", "windows", "cracked", "cracks", "merged",
                 "missed", "false_positives", "member_visits", "estimated_length_m", "dfn_error"});
  for (const SweepPoint& p : sweep.points)
    for (std::size_t k = 0; k < p.draws.size(); ++k) {
      const SweepDraw& d = p.draws[k];
      csv.row(p.ratio, k, d.phase.x, d.phase.y, d.windows, d.cracked, d.cracks, d.merged, d.missed,
              d.false_positives, d.member_visits, d.estimated_length, d.error);
    }
  csv.close();
}

void write_sweep_png(const std::filesystem::path& path, const SweepResult& sweep,
                     const std::string& title) {
  plot::LinePlot lp;
  lp.title = title.empty() ? "crack length error versus window size" : title;
  lp.x_axis.label = "R_w / 2R";
  lp.y_axis.label = "relative length error";
  const std::vector<double> x = sweep.ratios(), e = sweep.errors();
  const bool several = sweep.options.phases > 1;
  if (several) {
    std::vector<double> lo, hi;
    for (const SweepPoint& p : sweep.points) {
      lo.push_back(p.statistics.p10);
      hi.push_back(p.statistics.p90);
    }
    lp.add_band(x, lo, hi, 0);
  }
  lp.add(several ? fmt::format("DFN length error, mean of {} grid phases (band: 10-90 %)",
                               sweep.options.phases)
                 : std::string("DFN length error"),
         x, e, plot::LineStyle::line_and_markers)
      .color = 0;
  std::vector<double> dx, d;
  for (std::size_t k = 0; k < sweep.optimal.first_differences.size(); ++k) {
    dx.push_back(x[k + 1]);
    d.push_back(sweep.optimal.first_differences[k]);
  }
  if (!d.empty()) lp.add("first difference", dx, d, plot::LineStyle::dashed);
  const std::size_t t = sweep.optimal.tolerance_index, kn = sweep.optimal.knee_index;
  lp.annotate(x[t], e[t],
              fmt::format("{}: {:.1f}", kn == t ? "tolerance and knee" : "tolerance", x[t]));
  if (kn != t) lp.annotate(x[kn], e[kn], fmt::format("knee: {:.1f}", x[kn]));
  lp.save_png(path.string());
}

namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json draw_json(const SweepDraw& d) {
  return {{"phase", {d.phase.x, d.phase.y}},
          {"windows", d.windows},
          {"cracked_windows", d.cracked},
          {"cracks", d.cracks},
          {"merged", d.merged},
          {"missed", d.missed},
          {"false_positives", d.false_positives},
          {"member_visits", d.member_visits},
          {"estimated_total_length_m", d.estimated_length},
          {"dfn_relative_length_error", number_or_null(d.error)}};
}

}  // namespace

nlohmann::json sweep_json(const SweepResult& sweep) {
  nlohmann::json pts = nlohmann::json::array();
  for (const SweepPoint& p : sweep.points) {
    nlohmann::json j = inversion_json(p.inversion.result);
    j["ratio"] = p.ratio;
    j["radius_m"] = p.radius;
    j["windows"] = p.windows;
    j["cracked_windows"] = p.cracked;
    j["matrix_value"] = p.inversion.binary.matrix_value;
    j["threshold"] = p.inversion.binary.threshold;
    j["mauldon"] = {{"windows", p.mauldon_windows},
                    {"n", p.mauldon_n},
                    {"m", p.mauldon_m},
                    {"mean_length_m", number_or_null(p.mauldon_mean_length)},
                    {"p21", p.mauldon_p21},
                    {"p20", p.mauldon_p20}};
    const ErrorStatistics& e = p.statistics;
    j["error"] = {{"draws", e.count},
                  {"mean", number_or_null(e.mean)},
                  {"std", number_or_null(e.std)},
                  {"p10", number_or_null(e.p10)},
                  {"p90", number_or_null(e.p90)}};
    j["cost"] = {{"mean_windows", p.mean_windows},
                 {"mean_member_visits", p.mean_member_visits},
                 {"map_cpu_seconds", p.map_cpu_seconds}};
    nlohmann::json draws = nlohmann::json::array();
    for (const SweepDraw& d : p.draws) draws.push_back(draw_json(d));
    j["draws"] = std::move(draws);
    pts.push_back(std::move(j));
  }
  const std::vector<double> x = sweep.ratios();
  const OptimumWithInterval& o = sweep.interval;
  const SweepOptions& so = sweep.options;
  return {{"mean_radius_m", sweep.mean_radius},
          {"grid_phases", so.phases},
          {"layout", to_string(so.layout)},
          {"spacing_factor", so.spacing_factor},
          {"length_estimator", to_string(so.inversion.length)},
          {"tolerance", so.tolerance},
          {"points", std::move(pts)},
          {"first_differences", sweep.optimal.first_differences},
          {"optimal_ratio_tolerance", x[sweep.optimal.tolerance_index]},
          {"optimal_ratio_knee", x[sweep.optimal.knee_index]},
          {"optimal_ratio_tolerance_interval", {o.tolerance.lo, o.tolerance.hi}},
          {"optimal_ratio_knee_interval", {o.knee.lo, o.knee.hi}},
          {"optimal_ratio_tolerance_censored", o.censored},
          {"bootstrap", {{"replicates", so.bootstrap.replicates}, {"level", so.bootstrap.level}}}};
}

}  // namespace demdfn
