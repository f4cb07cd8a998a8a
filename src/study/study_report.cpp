#include "study/study_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <fstream>

#include "io/csv_writer.hpp"
#include "lab/test_curve.hpp"
#include "output/measure_params.hpp"
#include "output/model_summary.hpp"
#include "study/paper_reference.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

std::string num(double v, int digits = 2) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

std::string range_text(double lo, double hi) {
  if (!std::isfinite(lo)) return "n/a";
  return lo == hi ? num(lo, 1) : fmt::format("{:.1f}-{:.1f}", lo, hi);
}

// How our range [lo, hi] of optimal windows sits against the paper's [a, b]. An optimum whose
// error is above the paper's own error level is not an agreement, wherever it lies.
std::string range_verdict(double lo, double hi, double a, double b, double error_at_optimal,
                          double level) {
  if (!std::isfinite(lo)) return "no result";
  const std::string range = lo == hi ? num(lo, 1) : fmt::format("{:.1f}-{:.1f}", lo, hi);
  if (level > 0.0 && std::isfinite(error_at_optimal) && error_at_optimal > level)
    return fmt::format(
        "does not agree: the error at the optimum, {:.3f}, is above the paper's level {:g}",
        error_at_optimal, level);
  if (lo >= a - 1e-9 && hi <= b + 1e-9)
    return fmt::format("agrees: {} lies inside the paper's {:g}-{:g}", range, a, b);
  if (hi < a - 1e-9 || lo > b + 1e-9)
    return fmt::format("differs: {} lies entirely {} the paper's {:g}-{:g}", range,
                       hi < a ? "below" : "above", a, b);
  return fmt::format("partly agrees: {} overlaps the paper's {:g}-{:g}", range, a, b);
}

// Agreement: the typical error (median) within twice the paper's level and the large ones
// (90th percentile) within three times it.
std::string error_verdict(double median, double p90, double level) {
  if (!std::isfinite(median)) return "no result";
  if (median > 2.0 * level)
    return fmt::format("differs: the median {:.3f} is {:.1f} times the paper's level {:g}", median,
                       median / level, level);
  if (p90 > 3.0 * level)
    return fmt::format(
        "partly agrees: the median {:.3f} is within twice the paper's level {:g}, but one in ten "
        "exceeds {:.3f} ({:.1f} times it)",
        median, level, p90, p90 / level);
  return fmt::format(
      "agrees: median {:.3f} within twice and 90 % {:.3f} within three times the paper's level "
      "{:g}",
      median, p90, level);
}

// The verdict on a crack study's optima: censored optima (every window passed) are no value to
// compare, only a lower bound; the others are compared with the paper's range.
std::string optimum_verdict(const StageStatistics& s, const PaperReference& ref) {
  if (s.models == 0) return "no result";
  if (s.censored == s.models)
    return fmt::format(
        "undetermined: in all {} models every window swept passed, so the optimum is {:.1f} or "
        "larger",
        s.models, s.optimal_max);
  const std::string v = range_verdict(s.uncensored_min, s.uncensored_max, ref.optimal_min,
                                      ref.optimal_max, s.error_at_optimal_median, ref.error_level);
  if (s.censored == 0) return v;
  return fmt::format(
      "{} ({} of {} models not censored; the other {} have an optimum of {:.1f} or "
      "larger)",
      v, s.models - s.censored, s.models, s.censored, s.optimal_max);
}

// Whether the mean curves rise beyond R_w/2R = 1, from their slopes there.
std::string rise_text(const StageStatistics& s) {
  if (!std::isfinite(s.slope_median)) return "n/a (fewer than three windows at or above 1)";
  return fmt::format("rise in {} of {} models, fall in {} (median slope {:+.3f} per unit R_w/2R)",
                     s.rising, s.models, s.falling, s.slope_median);
}

std::string count_outcomes(const std::vector<ModelResult>& results, ModelOutcome o) {
  std::size_t n = 0;
  for (const ModelResult& r : results) n += r.status.outcome == o;
  return fmt::format("{}", n);
}

std::string material_lines(const Config& c) {
  const BondParams& b = c.material.bond;
  std::string lines = fmt::format(
      "- Sample: {}; {} packing, R = {:g} mm; thickness {:g} m.\n",
      c.sample.shape == SampleParams::Shape::disc
          ? fmt::format("disc of diameter {:g} mm", 1e3 * c.sample.diameter)
          : fmt::format("{:g} mm x {:g} mm rectangle", 1e3 * c.sample.width, 1e3 * c.sample.height),
      c.packing.kind == PackingParams::Kind::hexagonal ? "hexagonal"
      : c.packing.kind == PackingParams::Kind::square  ? "square"
                                                       : "polydisperse",
      1e3 * c.packing.radius, c.sample.thickness);
  lines += fmt::format(
      "- Micro-parameters (the paper gives none; typical bonded-rock values): density {:g} kg/m^3, "
      "bond E_c = {:g} GPa, "
      "kn/ks = {:g}, tensile strength {:g} MPa, cohesion {:g} MPa; contact friction {:g}; joint "
      "friction {:g}; local "
      "damping {:g}.\n",
      c.material.density, b.stiffness.modulus.value_or(0.0) * 1e-9,
      b.stiffness.stiffness_ratio.value_or(0.0), b.tensile_strength * 1e-6, b.cohesion * 1e-6,
      c.material.contact.friction, c.material.joint.friction, c.solver.damping);
  const char* test = c.test.kind == TestParams::Kind::tension ? "uniaxial tension (grips)"
                     : c.test.kind == TestParams::Kind::compression
                         ? "uniaxial compression (platens)"
                     : c.test.kind == TestParams::Kind::brazilian ? "Brazilian test (platens)"
                                                                  : "none";
  lines += fmt::format(
      "- Test: {} at an axial strain rate of {:g}/s, until the stress falls to {:g} of the peak.\n",
      test, c.test.strain_rate, c.test.post_peak_fraction);
  std::string ratios;
  for (double r : c.measure.window_ratios)
    ratios += fmt::format("{}{:.1f}", ratios.empty() ? "" : ", ", r);
  std::string stages;
  for (const StageParams& s : c.stages)
    stages += fmt::format("{}'{}'", stages.empty() ? "" : ", ", s.name);
  lines += fmt::format(
      "- Windows: R_w/2R = {} on {} grids of spacing {:g} R_w, {} grid phase(s) each (counting "
      "rule '{}'), at the stages {}.\n",
      ratios, name_of(c.measure.layout), c.measure.spacing_factor, c.measure.grid_phases,
      to_string(c.measure.rule), stages);
  return lines;
}

std::string macro_line(const std::vector<ModelResult>& results, TestParams::Kind test) {
  std::vector<double> e, nu, peak, sigma_t;
  std::size_t no_peak = 0, invalid_nu = 0, available = 0;
  for (const ModelResult& r : results)
    if (r.available) {
      ++available;
      e.push_back(r.youngs_modulus);
      if (poisson_ratio_valid(r.poisson_ratio))
        nu.push_back(r.poisson_ratio);
      else
        ++invalid_nu;
      if (r.has_peak) {
        peak.push_back(r.peak_stress);
        sigma_t.push_back(r.tensile_strength);
      } else {
        ++no_peak;
      }
    }
  if (available == 0) return {};
  const auto median = [](std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const std::string peak_note =
      no_peak
          ? fmt::format(" ({} model(s) stopped before a peak: no peak reached, left out)", no_peak)
          : std::string();
  if (test == TestParams::Kind::brazilian)
    return sigma_t.empty()
               ? std::string("- Macro response: no peak reached, so no Brazilian strength.\n")
               : fmt::format(
                     "- Macro response: Brazilian tensile strength 2F/(pi D t) = {:.2f} MPa{}.\n",
                     median(sigma_t) * 1e-6, peak_note);
  const std::string nu_text =
      nu.empty() ? std::string("invalid in every model")
                 : fmt::format("{:.3f}", median(nu)) +
                       (invalid_nu ? fmt::format(" ({} invalid value(s) left out: outside "
                                                 "(-1, 0.5), see models.csv)",
                                                 invalid_nu)
                                   : std::string());
  const std::string peak_text =
      peak.empty() ? std::string("no peak reached")
                   : fmt::format("peak stress {:.1f} MPa{}", median(peak) * 1e-6, peak_note);
  return fmt::format(
      "- Macro response (median over the models, fractured samples): E = {:.1f} GPa, nu = {}, "
      "{}.\n",
      median(e) * 1e-9, nu_text, peak_text);
}

std::vector<std::string> arrangements_of(const std::vector<ModelResult>& results) {
  std::vector<std::string> out;
  for (const ModelResult& r : results)
    if (std::find(out.begin(), out.end(), r.model->arrangement) == out.end())
      out.push_back(r.model->arrangement);
  return out;
}

// What the curves rest on: maps per window size and model.
std::string statistics_line(const StudyPlan& plan, const std::vector<ModelResult>& pooled) {
  std::size_t draws = 0, realisations = 1;
  for (const ModelResult& r : pooled)
    if (r.available && !r.curves.empty() && !r.curves.front().draws.empty()) {
      draws = std::max(draws, r.curves.front().draws.front().size());
      realisations = std::max(realisations, r.realisations);
    }
  return fmt::format(
      "Each point of an error curve is the mean DFN length error of {} maps ({} grid phase(s) x "
      "{} packing realisation(s)); the figures shade the 10-90 % band of the maps. Crack lengths "
      "by the '{}' estimator, window layout '{}' with spacing {:g} R_w "
      "(docs/coordination.md). Each optimum carries a bootstrap interval (90 %) over the maps; "
      "an optimum at the largest ratio swept, {:.1f}, is censored: every window passed, the "
      "optimum is that size or larger.\n\n",
      draws, plan.base.measure.grid_phases, realisations,
      name_of(plan.base.measure.length_estimator), name_of(plan.base.measure.layout),
      plan.base.measure.spacing_factor, plan.base.measure.window_ratios.back());
}

void crack_comparison(std::string& md, nlohmann::json& summary, const StudyOutcome& o) {
  const StudyPlan& plan = *o.plan;
  const PaperReference& ref =
      plan.kind == StudyKind::single_crack ? paper_single_crack() : paper_double_crack();
  md += fmt::format("## Results beside the paper ({})\n\n", ref.figure);
  md += fmt::format(
      "At the stage '{}' (the inserted cracks are the ground truth). Optimal window: the largest "
      "R_w/2R whose mean error stays within {:g} of the smallest window's (tolerance criterion, "
      "docs/coordination.md); the knee of the curve is given too. ",
      plan.stage_names.front(), plan.base.measure.tolerance);
  md += statistics_line(plan, o.pooled);
  md +=
      "| arrangement | models | error, R_w/2R < 1: median / 90 % / max | paper | verdict | merged "
      "below 1 | optimal R_w/2R (intervals) | censored | error at optimum (median) | knee | paper "
      "| verdict | beyond R_w/2R = 1 |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json stats = nlohmann::json::object();
  for (const std::string& a : arrangements_of(o.pooled)) {
    const StageStatistics s = stage_statistics(o.pooled, 0, a);
    stats[a] = to_json(s);
    md += fmt::format(
        "| {} | {} | {} / {} / {} | {} | {} | {} | {} ({}) | {} | {} | {} | {:g}-{:g} | {} | {} "
        "|\n",
        a, s.models, num(s.error_median, 3), num(s.error_p90, 3), num(s.error_max, 3),
        ref.error_text, error_verdict(s.error_median, s.error_p90, ref.error_level),
        s.models_merged, range_text(s.optimal_min, s.optimal_max),
        range_text(s.interval_min, s.interval_max), s.censored, num(s.error_at_optimal_median, 3),
        range_text(s.knee_min, s.knee_max), ref.optimal_min, ref.optimal_max,
        optimum_verdict(s, ref), rise_text(s));
  }
  summary["statistics"] = stats;
  md +=
      "\nThe paper's claim that the optimal window follows the crack's projection on the "
      "window grid (its x axis, with the load along y), against the projection across the "
      "load (the same with the load along y; `--loading-axis x` separates them): Spearman "
      "rank correlation of the optima with each, per stage.\n\n| stage | loading axis | "
      "models | with L cos(dip) on the grid | with the projection across the load |\n"
      "|---|---|---|---|---|\n";
  nlohmann::json projection = nlohmann::json::object();
  for (std::size_t k = 0; k < plan.stage_names.size(); ++k) {
    const ProjectionTest t = projection_test(o.pooled, k, plan.base.test.loading_axis_deg);
    md += fmt::format("| {} | {:g} deg | {} | {} | {} |\n", plan.stage_names[k], t.loading_axis_deg,
                      t.models, num(t.rho_grid, 2), num(t.rho_across_load, 2));
    projection[plan.stage_names[k]] = {{"models", t.models},
                                       {"loading_axis_deg", t.loading_axis_deg},
                                       {"spearman_grid", finite_or_null(t.rho_grid)},
                                       {"spearman_across_load", finite_or_null(t.rho_across_load)}};
  }
  summary["projection_test"] = projection;
  md +=
      "\n*Optimal R_w/2R*: the range of the models' optima, and in brackets the union of their "
      "bootstrap intervals. *Censored*: models whose optimum is the largest ratio swept (read "
      "\"at least\"). *Beyond R_w/2R = 1*: the least-squares slope of each model's mean curve "
      "over the ratios from 1 up; a model rises (falls) when its slope is above (below) zero by "
      "more than twice its standard error.\n\n"
      "*Merged below 1*: models in which two true cracks are read as one component in some "
      "window with R_w/2R < 1; the error of such a window is about 0.5 (two cracks, one length). "
      "Closely spaced pairs (stacked, 0.2 L apart) merge first: the paper also finds the largest "
      "errors for stacked cracks, and attributes them to stress shielding.\n";
  summary["paper"] = {{"error_level", ref.error_level},
                      {"optimal_min", ref.optimal_min},
                      {"optimal_max", ref.optimal_max}};
  md += "\n";
  if (plan.stage_names.size() > 1) {
    md +=
        "### Every measurement stage\n\n| stage | error, R_w/2R < 1: median / 90 % | optimal "
        "R_w/2R (intervals) | censored | beyond R_w/2R = 1 |\n|---|---|---|---|---|\n";
    nlohmann::json by_stage = nlohmann::json::object();
    for (std::size_t k = 0; k < plan.stage_names.size(); ++k) {
      const StageStatistics s = stage_statistics(o.pooled, k);
      by_stage[plan.stage_names[k]] = to_json(s);
      md += fmt::format("| {} | {} / {} | {} ({}) | {} | {} |\n", plan.stage_names[k],
                        num(s.error_median, 3), num(s.error_p90, 3),
                        range_text(s.optimal_min, s.optimal_max),
                        range_text(s.interval_min, s.interval_max), s.censored, rise_text(s));
    }
    summary["stages"] = by_stage;
    md +=
        "\nAfter loading, bonds broken by the test (mostly at the crack tips) lower the "
        "coordination numbers too, so the cracks read from the maps are the grown cracks: their "
        "error against the inserted length measures the growth as much as the method.\n\n";
  }
}

void case_comparison(std::string& md, nlohmann::json& summary, const StudyOutcome& o) {
  const StudyPlan& plan = *o.plan;
  const PaperReference& ref = plan.kind == StudyKind::case_1 ? paper_case_1() : paper_case_2();
  md += fmt::format("## Input\n\n{}. {} traces, {:.1f} mm in all, median length {:.1f} mm.\n\n",
                    plan.case_input.description,
                    plan.case_input.facts["dfn"]["fractures"].get<std::size_t>(),
                    1e3 * plan.case_input.facts["dfn"]["total_length_m"].get<double>(),
                    1e3 * plan.case_input.facts["dfn"]["median_length_m"].get<double>());
  if (plan.case_input.facts.contains("example_truth"))
    md += fmt::format(
        "The example's ground truth has {} traces, {:.1f} mm in all: the pipeline recovered {:.1f} "
        "% of "
        "the trace length.\n\n",
        plan.case_input.facts["example_truth"]["fractures"].get<std::size_t>(),
        1e3 * plan.case_input.facts["example_truth"]["total_length_m"].get<double>(),
        100.0 * plan.case_input.facts["dfn"]["total_length_m"].get<double>() /
            plan.case_input.facts["example_truth"]["total_length_m"].get<double>());
  summary["input"] = plan.case_input.facts;
  summary["input"]["description"] = plan.case_input.description;
  const ModelResult& r = o.results.front();
  md += fmt::format("## Results beside the paper ({})\n\n", ref.figure);
  if (!r.available) {
    md += fmt::format("The model has no results ({}).\n\n", r.missing);
    return;
  }
  const SweepCurve& c = r.curves.front();
  md += "| quantity | demdfn | paper |\n|---|---|---|\n";
  md += fmt::format("| intact matrix coordination (smallest window) | {} | about 6 |\n",
                    num(c.matrix_value, 2));
  md += fmt::format("| DFN length error at R_w/2R = {:.1f} / {:.1f} | {} / {} | |\n",
                    c.ratios.front(), c.ratios.back(), num(c.errors.front(), 3),
                    num(c.errors.back(), 3));
  md += fmt::format(
      "| optimal R_w/2R (tolerance, bootstrap interval / knee, interval) | {:.1f}{} ({}) / {:.1f} "
      "({}) | {} |\n",
      c.optimal_tolerance, c.censored ? " or larger" : "",
      range_text(c.tolerance_interval.lo, c.tolerance_interval.hi), c.optimal_knee,
      range_text(c.knee_interval.lo, c.knee_interval.hi), ref.optimal_text);
  const std::size_t at = index_of(c.ratios, c.optimal_tolerance);
  md += fmt::format(
      "| at the optimum: cracks found / merged / missed traces / false positives (centred grid) | "
      "{} / {} / {} / {} | |\n",
      c.cracks[at], c.merged[at], c.missed[at], c.false_positives[at]);
  md += fmt::format(
      "| at the optimum: mean error (10-90 % of {} maps); cost per map: windows, member visits, "
      "CPU | {} ({}-{}); {:.0f}, {:.0f}, {:.3f} s | |\n",
      c.draws[at].size(), num(c.errors[at], 3), num(c.error_p10[at], 3), num(c.error_p90[at], 3),
      c.windows[at], c.member_visits[at], c.map_cpu_seconds[at]);
  const double best = c.best_ratio();
  md += fmt::format("| window with the smallest mean error | {:.1f} (error {}) | |\n", best,
                    num(c.error_at(best), 3));
  if (o.guideline)
    md += fmt::format(
        "| guideline (`demdfn recommend`, median trace L/2R = {:.1f}) | {:.2f} (interval "
        "{:.2f}-{:.2f}) | |\n",
        o.guideline->length_ratio, o.guideline->window_ratio, o.guideline->window_ratio_lo,
        o.guideline->window_ratio_hi);
  const std::string peak_text =
      r.has_peak ? fmt::format("{:.1f} MPa", r.peak_stress * 1e-6) : std::string("no peak reached");
  if (plan.kind == StudyKind::case_2)
    md += fmt::format("| Brazilian tensile strength | {} | |\n",
                      r.has_peak ? fmt::format("{:.1f} MPa", r.tensile_strength * 1e-6)
                                 : std::string("no peak reached"));
  md += fmt::format("| peak stress / force mismatch before the peak | {} / {:.1f} % | |\n",
                    peak_text, 100.0 * r.force_mismatch);
  // Within one window step (0.1) of the paper's value counts as agreement; the paper gives no
  // error level for its cases, so its loosest one for crack recovery (double cracks, 0.1)
  // decides whether a window recovers the DFN at all.
  const double level = paper_double_crack().error_level;
  const auto verdict = [&](double lo, double hi, double error) {
    return range_verdict(lo, hi, ref.optimal_min - 0.1, ref.optimal_max + 0.1, error, level);
  };
  md += fmt::format(
      "\nOptimal window (tolerance criterion) {:.1f}{}, interval {}: {}. Smallest mean error at "
      "{:.1f}: {}. (Paper: {}; within one window step of 0.1 counts as agreement; an error above "
      "{:g}, the paper's level for double cracks, does not.)\n\n",
      c.optimal_tolerance, c.censored ? " or larger" : "",
      range_text(c.tolerance_interval.lo, c.tolerance_interval.hi),
      verdict(c.tolerance_interval.lo, c.tolerance_interval.hi, c.errors[at]), best,
      verdict(best, best, c.error_at(best)), ref.optimal_text, level);
  summary["optimal_ratio_interval"] = {c.tolerance_interval.lo, c.tolerance_interval.hi};
  summary["optimal_ratio_censored"] = c.censored;
  summary["error_at_optimal"] = c.errors[at];
  summary["best_ratio"] = best;
  summary["optimal_ratio"] = c.optimal_tolerance;
  summary["optimal_ratio_knee"] = c.optimal_knee;
  summary["matrix_value"] = c.matrix_value;
  summary["errors"] = c.errors;
  summary["ratios"] = c.ratios;
  if (o.guideline) summary["guideline"] = to_json(*o.guideline);
}

// The models without results, first in the report: failed ones with the first line of their
// error, missing ones (collected before every shard had run) with what is missing.
void failures_table(std::string& md, nlohmann::json& summary, const StudyOutcome& o) {
  nlohmann::json list = nlohmann::json::array();
  std::string rows;
  for (const ModelResult& r : o.results) {
    if (r.available) continue;
    std::string why = r.status.error.empty() ? "missing " + r.missing
                                             : r.status.error.substr(0, r.status.error.find('\n'));
    list.push_back(
        {{"model", r.model->name}, {"outcome", name_of(r.status.outcome)}, {"reason", why}});
    for (std::size_t at = why.find('|'); at != std::string::npos; at = why.find('|', at + 2))
      why.replace(at, 1, "\\|");
    rows += fmt::format("| [{}](models/{}/) | {} | {} |\n", r.model->name, r.model->name,
                        name_of(r.status.outcome), why);
  }
  summary["without_results"] = list;
  if (rows.empty()) return;
  md += fmt::format(
      "## Models without results ({})\n\nEach folder's `log.txt` has the details; rerunning the "
      "same command runs these models again and reuses the others.\n\n| model | outcome | reason "
      "|\n|---|---|---|\n",
      list.size());
  md += rows + "\n";
}

void models_table(std::string& md, const StudyOutcome& o) {
  md +=
      "## Models\n\n| model | L/2R | dip (deg) | optimal R_w/2R (interval) | mean error at "
      "smallest / optimal | peak (MPa) | nu | bond breaks | outcome | time (s) |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ModelResult& r : o.pooled) {
    if (!r.available) {
      md += fmt::format(
          "| {} | | | | | | | | {} ({}) | {:.1f} |\n", r.model->group, name_of(r.status.outcome),
          r.status.error.empty() ? "missing " + r.missing : r.status.error, r.status.seconds);
      continue;
    }
    const SweepCurve& c = r.curves.front();
    const std::string link =
        r.realisations > 1 ? fmt::format("{} ({} realisations)", r.model->group, r.realisations)
                           : fmt::format("[{}](models/{}/)", r.model->name, r.model->name);
    md += fmt::format(
        "| {} | {:.0f} | {:g} | {:.1f}{} ({}) | {} / {} | {} | {} | {} | {} | {:.1f} |\n", link,
        r.model->length > 0 ? r.length_ratio() : 0.0, r.model->dip_deg, c.optimal_tolerance,
        c.censored ? "+" : "", range_text(c.tolerance_interval.lo, c.tolerance_interval.hi),
        num(c.errors.front(), 3), num(c.error_at(c.optimal_tolerance), 3),
        r.has_peak ? num(r.peak_stress * 1e-6, 1) : std::string("no peak reached"),
        poisson_ratio_valid(r.poisson_ratio)
            ? num(r.poisson_ratio, 3)
            : "invalid" + (r.poisson_note.empty() ? std::string() : " (" + r.poisson_note + ")"),
        r.cracks, name_of(r.status.outcome), r.wall_seconds);
  }
  md += "\n*+*: censored optimum (the largest ratio swept): that size or larger.\n\n";
}

}  // namespace

void write_study_report(StudyOutcome& o) {
  const StudyPlan& plan = *o.plan;
  std::string md =
      fmt::format("# demdfn study {}{}\n\n", name_of(plan.kind), plan.quick ? " (quick)" : "");
  const std::string missing = count_outcomes(o.results, ModelOutcome::missing);
  md += fmt::format(
      "{} models ({} computed, {} resumed, {} already done, {} failed{}) in {:.0f} s.\n\n",
      o.results.size(), count_outcomes(o.results, ModelOutcome::computed),
      count_outcomes(o.results, ModelOutcome::resumed),
      count_outcomes(o.results, ModelOutcome::reused),
      count_outcomes(o.results, ModelOutcome::failed),
      missing == "0" ? std::string() : ", " + missing + " missing", o.wall_seconds);
  md += "## Set-up\n\n" + material_lines(plan.base) + macro_line(o.results, plan.base.test.kind) +
        "- Every value: [base_config.toml](base_config.toml); each model's resolved config is in "
        "its folder.\n\n";
  nlohmann::json summary = {{"study", name_of(plan.kind)},
                            {"quick", plan.quick},
                            {"models", o.results.size()},
                            {"wall_seconds", o.wall_seconds},
                            {"stages", plan.stage_names}};
  summary["computed"] = std::stoi(count_outcomes(o.results, ModelOutcome::computed));
  summary["reused"] = std::stoi(count_outcomes(o.results, ModelOutcome::reused));
  summary["failed"] = std::stoi(count_outcomes(o.results, ModelOutcome::failed));
  summary["missing"] = std::stoi(missing);
  failures_table(md, summary, o);
  if (plan.kind == StudyKind::case_1 || plan.kind == StudyKind::case_2) {
    case_comparison(md, summary, o);
  } else {
    crack_comparison(md, summary, o);
  }
  md += fmt::format("## Figures (stage '{}')\n\n", plan.stage_names.front());
  nlohmann::json figures = nlohmann::json::array();
  for (const StudyFigure& f : o.figures) {
    md += fmt::format("![{}]({})\n\n*{}*\n\n", f.caption, f.file, f.caption);
    figures.push_back(f.file);
  }
  summary["figures"] = figures;
  models_table(md, o);
  md +=
      "## Files\n\n- `error_curves.csv`: error per model, stage and R_w/2R, with first differences "
      "and crack counts.\n"
      "- `optimal_windows.csv`: optimal R_w/2R per model and stage (the table `demdfn recommend "
      "--table` reads).\n"
      "- `models.csv`: macro results and timings per model.\n"
      "- `models/<name>/`: each model's run folder (config.toml, summary.json, stress_strain.*, "
      "stages/<stage>/ with "
      "its maps and window sweep).\n";
  write_text_file(plan.dir / "REPORT.md", md);
  o.summary = summary;
  write_json(plan.dir / "summary.json", summary);
}

void write_paper_report(const fs::path& dir, const std::vector<StudyOutcome>& studies,
                        double wall_seconds, bool quick) {
  std::string md = fmt::format("# demdfn study paper{}: Xu et al. (2021) reproduced\n\n",
                               quick ? " (quick)" : "");
  md += fmt::format("All four studies in {:.0f} s ({:.1f} min). Each has its own report:\n\n",
                    wall_seconds, wall_seconds / 60.0);
  nlohmann::json summary = {{"study", "paper"}, {"quick", quick}, {"wall_seconds", wall_seconds}};
  md += "| study | models | headline | paper | report |\n|---|---|---|---|---|\n";
  for (const StudyOutcome& o : studies) {
    const std::string name = name_of(o.plan->kind);
    const std::string folder = fs::relative(o.plan->dir, dir).string();
    std::string headline, paper;
    const nlohmann::json& s = o.summary;
    if (o.plan->kind == StudyKind::single_crack || o.plan->kind == StudyKind::double_crack) {
      const PaperReference& ref =
          o.plan->kind == StudyKind::single_crack ? paper_single_crack() : paper_double_crack();
      const StageStatistics st = stage_statistics(o.pooled, 0);
      headline = fmt::format(
          "error (R_w/2R < 1) median {}; optimal R_w/2R {} (intervals {}; {} of {} censored); "
          "beyond 1 the curves {}",
          num(st.error_median, 3), range_text(st.optimal_min, st.optimal_max),
          range_text(st.interval_min, st.interval_max), st.censored, st.models, rise_text(st));
      paper = fmt::format("{}; {}", ref.error_text, ref.optimal_text);
    } else {
      const PaperReference& ref =
          o.plan->kind == StudyKind::case_1 ? paper_case_1() : paper_case_2();
      headline =
          s.contains("optimal_ratio")
              ? fmt::format(
                    "optimal R_w/2R {:.1f}{} (interval {:.1f}-{:.1f}); smallest "
                    "mean error at {:.1f}",
                    s["optimal_ratio"].get<double>(),
                    s["optimal_ratio_censored"].get<bool>() ? " or larger" : "",
                    s["optimal_ratio_interval"][0].get<double>(),
                    s["optimal_ratio_interval"][1].get<double>(), s["best_ratio"].get<double>())
              : std::string("no result");
      paper = ref.optimal_text;
    }
    md += fmt::format("| {} | {} | {} | {} | [{}/REPORT.md]({}/REPORT.md) |\n", name,
                      o.results.size(), headline, paper, folder, folder);
    summary["studies"][name] = s;
  }
  double measure = 0.0;
  for (const StudyOutcome& o : studies)
    for (const ModelResult& r : o.results) measure += r.measure_cpu_seconds;
  md += fmt::format(
      "\nThe coordination measurements of every stage (maps and window sweeps) took {:.1f} s of "
      "CPU in all (`measure_cpu_seconds` of the stages' stage.json).\n",
      measure);
  summary["measure_cpu_seconds"] = measure;
  md += "\nThe combined `optimal_windows.csv` here is the table `demdfn recommend` ships with.\n\n";
  for (const StudyOutcome& o : studies) {
    const std::string folder = fs::relative(o.plan->dir, dir).string();
    md += fmt::format("## {}\n\n", name_of(o.plan->kind));
    for (const StudyFigure& f : o.figures)
      if (f.file.find("optimal_") != std::string::npos ||
          f.file.find("error_case") != std::string::npos || f.file.find("rw") != std::string::npos)
        md += fmt::format("![{}]({}/{})\n\n", f.caption, folder, f.file);
  }
  write_text_file(dir / "REPORT.md", md);
  write_json(dir / "summary.json", summary);
}

}  // namespace demdfn
