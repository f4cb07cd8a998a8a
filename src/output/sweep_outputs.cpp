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
  CsvWriter csv(path, {"ratio", "radius_m", "windows", "cracked", "cracks", "merged", "missed",
                       "false_positives", "dfn_error", "mean_crack_error", "first_difference",
                       "mauldon_windows", "mauldon_n", "mauldon_m", "mauldon_mean_length_m",
                       "mauldon_p21", "mauldon_p20"});
  for (std::size_t k = 0; k < sweep.points.size(); ++k) {
    const SweepPoint& p = sweep.points[k];
    const InversionResult& r = p.inversion.result;
    csv.row(p.ratio, p.radius, p.windows, p.cracked, r.cracks.size(), r.merged_ids.size(),
            r.missed_ids.size(), r.false_positives.size(), p.error, r.mean_crack_error,
            k < sweep.optimal.first_differences.size() ? sweep.optimal.first_differences[k] : kNaN,
            p.mauldon_windows, p.mauldon_n, p.mauldon_m, p.mauldon_mean_length, p.mauldon_p21,
            p.mauldon_p20);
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
  lp.add("DFN length error", x, e, plot::LineStyle::line_and_markers);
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
                    {"mean_length_m", std::isfinite(p.mauldon_mean_length)
                                          ? nlohmann::json(p.mauldon_mean_length)
                                          : nlohmann::json()},
                    {"p21", p.mauldon_p21},
                    {"p20", p.mauldon_p20}};
    pts.push_back(std::move(j));
  }
  const std::vector<double> x = sweep.ratios();
  return {{"mean_radius_m", sweep.mean_radius},
          {"points", std::move(pts)},
          {"first_differences", sweep.optimal.first_differences},
          {"optimal_ratio_tolerance", x[sweep.optimal.tolerance_index]},
          {"optimal_ratio_knee", x[sweep.optimal.knee_index]}};
}

}  // namespace demdfn
