#include "study/study_figures.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "plot/line_plot.hpp"
#include "study/paper_reference.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> arrangements_of(const std::vector<ModelResult>& results) {
  std::vector<std::string> out;
  for (const ModelResult& r : results)
    if (std::find(out.begin(), out.end(), r.model->arrangement) == out.end())
      out.push_back(r.model->arrangement);
  return out;
}

template <class Get>
std::vector<double> distinct(const std::vector<ModelResult>& results, Get get) {
  std::vector<double> v;
  for (const ModelResult& r : results) v.push_back(get(r));
  std::sort(v.begin(), v.end());
  v.erase(
      std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
      v.end());
  return v;
}

const PaperReference& reference_of(const std::string& arrangement) {
  return arrangement == "single" ? paper_single_crack() : paper_double_crack();
}

std::string nice_arrangement(const std::string& a) {
  return a == "single" ? std::string("single crack") : a + " double cracks";
}

StudyFigure error_figure(const StudyPlan& plan, const std::vector<ModelResult>& results,
                         std::size_t stage, const std::string& arrangement, double dip) {
  plot::LinePlot lp;
  const std::string stage_name = plan.stage_names[stage];
  lp.title = fmt::format("{}, dip {:g} deg: crack length error (stage '{}')",
                         nice_arrangement(arrangement), dip, stage_name);
  lp.x_axis.label = "window size R_w / 2R";
  lp.y_axis.label = "relative crack length error |L_est - L| / L";
  lp.y_axis.min = 0.0;
  int colour = 0;
  std::size_t draws = 1;
  for (const ModelResult& r : results) {
    if (!r.available || r.model->arrangement != arrangement ||
        std::abs(r.model->dip_deg - dip) > 1e-9)
      continue;
    const SweepCurve& c = r.curves[stage];
    draws = std::max(draws, c.draws.empty() ? std::size_t{1} : c.draws.front().size());
    if (draws > 1) lp.add_band(c.ratios, c.error_p10, c.error_p90, colour);
    lp.add(fmt::format("L = {:g} mm (L/2R = {:.0f})", 1e3 * r.model->length, r.length_ratio()),
           c.ratios, c.errors, plot::LineStyle::line_and_markers)
        .color = colour++;
  }
  if (draws > 1) lp.title += fmt::format(": mean of {} maps, band 10-90 %", draws);
  const PaperReference& ref = reference_of(arrangement);
  lp.add_horizontal_line(ref.error_level,
                         fmt::format("paper: errors around {:g} for R_w/2R < 1", ref.error_level));
  lp.add_vertical_line(1.0, "R_w/2R = 1");
  lp.legend = plot::LegendPlace::outside_right;
  const std::string file = fmt::format("figures/error_{}_dip{:02.0f}.png", arrangement, dip);
  lp.save_png((plan.dir / file).string(), 1400, 800);
  return {
      file,
      fmt::format(
          "Error of the estimated crack length versus R_w/2R, {}, dip {:g} deg (paper: Figure {}).",
          nice_arrangement(arrangement), dip, arrangement == "single" ? "7" : "10")};
}

StudyFigure optimal_figure(const StudyPlan& plan, const std::vector<ModelResult>& results,
                           std::size_t stage, const std::string& arrangement) {
  plot::LinePlot lp;
  lp.title = fmt::format("{}: optimal window (stage '{}')", nice_arrangement(arrangement),
                         plan.stage_names[stage]);
  lp.x_axis.label = "crack size L / 2R";
  lp.y_axis.label = "optimal window size R_w / 2R";
  std::vector<ModelResult> mine;
  for (const ModelResult& r : results)
    if (r.available && r.model->arrangement == arrangement) mine.push_back(r);
  const auto markers = {plot::Marker::circle, plot::Marker::square, plot::Marker::triangle,
                        plot::Marker::diamond};
  std::size_t index = 0;
  const std::vector<double> dips =
      distinct(mine, [](const ModelResult& r) { return r.model->dip_deg; });
  std::vector<double> cx, cy;  // censored optima
  for (double dip : dips) {
    // The dips side by side around each L/2R, so that their intervals do not hide each other.
    const double shift =
        0.35 * (static_cast<double>(index) - 0.5 * (static_cast<double>(dips.size()) - 1.0));
    std::vector<double> x, y, ix, iy;
    for (const ModelResult& r : mine)
      if (std::abs(r.model->dip_deg - dip) < 1e-9) {
        const SweepCurve& c = r.curves[stage];
        x.push_back(r.length_ratio() + shift);
        y.push_back(c.optimal_tolerance);
        ix.insert(ix.end(), {x.back(), x.back(), kNaN});
        iy.insert(iy.end(), {c.tolerance_interval.lo, c.tolerance_interval.hi, kNaN});
        if (c.censored) cx.push_back(x.back()), cy.push_back(y.back());
      }
    const int colour = static_cast<int>(index);
    lp.add("", ix, iy, plot::LineStyle::line).color = colour;
    plot::Series& s =
        lp.add(fmt::format("dip {:g} deg", dip), x, y, plot::LineStyle::line_and_markers);
    s.color = colour;
    s.marker = *(markers.begin() + static_cast<long>(index++ % markers.size()));
  }
  if (!cx.empty()) {
    plot::Series& s = lp.add("at the largest window: the optimum is this or larger", cx, cy,
                             plot::LineStyle::markers);
    s.marker = plot::Marker::triangle;
    s.color = 7;
    s.marker_size = 14.0;
  }
  lp.title += " with bootstrap intervals (90 %)";
  const PaperReference& ref = reference_of(arrangement);
  lp.add_horizontal_line(ref.optimal_min,
                         fmt::format("paper range {:g}-{:g}", ref.optimal_min, ref.optimal_max));
  lp.add_horizontal_line(ref.optimal_max);
  const auto ratios = plan.base.measure.window_ratios;
  lp.y_axis.min = std::min(ref.optimal_min, *std::min_element(ratios.begin(), ratios.end())) - 0.05;
  lp.y_axis.max = std::max(ref.optimal_max, *std::max_element(ratios.begin(), ratios.end())) + 0.05;
  lp.legend = plot::LegendPlace::outside_right;
  const std::string file = fmt::format("figures/optimal_{}.png", arrangement);
  lp.save_png((plan.dir / file).string(), 1400, 800);
  return {
      file,
      fmt::format(
          "Optimal R_w/2R (tolerance criterion) versus L/2R per dip angle, {} (paper: Figure {}).",
          nice_arrangement(arrangement), arrangement == "single" ? "8" : "11")};
}

// The optimum against the crack's projection on the window grid's x axis and across the
// loading axis (the same with the load along y), for the paper's claim (study_results.hpp).
StudyFigure projection_figure(const StudyPlan& plan, const std::vector<ModelResult>& results,
                              std::size_t stage, const std::string& arrangement) {
  const double axis = plan.base.test.loading_axis_deg;
  plot::LinePlot lp;
  lp.title = fmt::format(
      "{}: optimal window against the crack's projection (load at {:g} deg, "
      "stage '{}')",
      nice_arrangement(arrangement), axis, plan.stage_names[stage]);
  lp.x_axis.label = "projected crack size / 2R";
  lp.y_axis.label = "optimal window size R_w / 2R";
  std::vector<double> gx, ax, y;
  for (const ModelResult& r : results)
    if (r.available && r.model->arrangement == arrangement) {
      gx.push_back(grid_projection(r));
      ax.push_back(projection_across(r, axis));
      y.push_back(r.curves[stage].optimal_tolerance);
    }
  const ProjectionTest t = projection_test(results, stage, axis, arrangement);
  lp.add(fmt::format("on the grid's x axis, L |cos dip| (Spearman {:.2f})", t.rho_grid), gx, y,
         plot::LineStyle::markers)
      .marker = plot::Marker::circle;
  plot::Series& s = lp.add(fmt::format("across the load, L |sin(dip - {:g})| (Spearman {:.2f})",
                                       axis, t.rho_across_load),
                           ax, y, plot::LineStyle::markers);
  s.marker = plot::Marker::triangle;
  s.marker_size = 10.0;
  lp.legend = plot::LegendPlace::outside_right;
  const std::string file = fmt::format("figures/optimal_projection_{}.png", arrangement);
  lp.save_png((plan.dir / file).string(), 1400, 800);
  return {file, fmt::format("Optimal R_w/2R against the crack's projection on the window grid "
                            "and across the loading axis ({:g} deg), {} (the paper's claim about "
                            "Figure 8; --loading-axis turns the load).",
                            axis, nice_arrangement(arrangement))};
}

std::vector<StudyFigure> case_figures(const StudyPlan& plan,
                                      const std::vector<ModelResult>& results, std::size_t stage) {
  std::vector<StudyFigure> figures;
  const ModelResult& r = results.front();
  const std::string stage_name = plan.stage_names[stage];
  for (const std::string& picture : plan.case_input.report_pictures)
    figures.push_back({picture, "Input: " + fs::path(picture).filename().string()});
  figures.push_back(
      {fs::relative(r.model->folder / "cracks.png", plan.dir).string(),
       "The DEM-DFN model after the test: joint disks and the fracture traces, bond breaks."});
  if (!r.available) return figures;
  const SweepCurve& c = r.curves[stage];
  plot::LinePlot lp;
  lp.title =
      fmt::format("{}: crack length error of the DFN (stage '{}')", name_of(plan.kind), stage_name);
  lp.x_axis.label = "window size R_w / 2R";
  lp.y_axis.label = "relative DFN length error";
  lp.y_axis.min = 0.0;
  const std::size_t draws = c.draws.empty() ? 1 : c.draws.front().size();
  if (draws > 1) lp.add_band(c.ratios, c.error_p10, c.error_p90, 0);
  lp.add(draws > 1 ? fmt::format("DFN length error, mean of {} maps (band: 10-90 %)", draws)
                   : std::string("DFN length error"),
         c.ratios, c.errors, plot::LineStyle::line_and_markers)
      .color = 0;
  lp.annotate(c.optimal_tolerance, c.error_at(c.optimal_tolerance),
              fmt::format("optimal: {:.1f}", c.optimal_tolerance));
  const PaperReference& ref = plan.kind == StudyKind::case_1 ? paper_case_1() : paper_case_2();
  lp.add_vertical_line(ref.optimal_min, fmt::format("paper: {}", ref.optimal_text));
  if (ref.optimal_max != ref.optimal_min) lp.add_vertical_line(ref.optimal_max);
  const std::string file = fmt::format("figures/error_{}.png", name_of(plan.kind));
  lp.save_png((plan.dir / file).string(), 1200, 800);
  figures.push_back(
      {file, "Error of the DFN length estimated from the coordination maps versus R_w/2R."});
  const auto maps = plan.base.measure.map_ratios.empty() ? plan.base.measure.window_ratios
                                                         : plan.base.measure.map_ratios;
  for (double ratio : maps) {
    const fs::path map = r.model->folder / "stages" / stage_name / "maps" /
                         fmt::format("coordination_rw{:.2f}.png", ratio);
    if (fs::exists(map))
      figures.push_back({fs::relative(map, plan.dir).string(),
                         fmt::format("Coordination map, R_w/2R = {:.2f} (paper: Figure {}).", ratio,
                                     plan.kind == StudyKind::case_1 ? "12" : "14")});
  }
  return figures;
}

}  // namespace

std::vector<StudyFigure> write_study_figures(const StudyPlan& plan,
                                             const std::vector<ModelResult>& results,
                                             std::size_t stage) {
  fs::create_directories(plan.dir / "figures");
  if (plan.kind == StudyKind::case_1 || plan.kind == StudyKind::case_2)
    return case_figures(plan, results, stage);
  std::vector<StudyFigure> figures;
  std::vector<ModelResult> available;
  for (const ModelResult& r : results)
    if (r.available) available.push_back(r);
  if (available.empty()) return figures;
  for (const std::string& arrangement : arrangements_of(available)) {
    for (double dip : distinct(available, [](const ModelResult& r) { return r.model->dip_deg; }))
      figures.push_back(error_figure(plan, available, stage, arrangement, dip));
    figures.push_back(optimal_figure(plan, available, stage, arrangement));
    figures.push_back(projection_figure(plan, available, stage, arrangement));
  }
  return figures;
}

}  // namespace demdfn
