#include "study/study_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <fstream>

#include "io/csv_writer.hpp"
#include "output/model_summary.hpp"
#include "study/paper_reference.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

std::string num(double v, int digits = 2) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "n/a";
}

std::string range_text(double lo, double hi) {
  if (!std::isfinite(lo)) return "n/a";
  return lo == hi ? num(lo, 1) : fmt::format("{:.1f}-{:.1f}", lo, hi);
}

// How our range [lo, hi] of optimal windows sits against the paper's [a, b].
std::string range_verdict(double lo, double hi, double a, double b) {
  if (!std::isfinite(lo)) return "no result";
  if (lo >= a - 1e-9 && hi <= b + 1e-9) return "agrees: inside the paper's range";
  if (hi < a - 1e-9 || lo > b + 1e-9)
    return fmt::format("differs: entirely {} the paper's range", hi < a ? "below" : "above");
  return "partly agrees: overlaps the paper's range";
}

// Agreement: the typical error (median) within twice the paper's level and the large ones
// (90th percentile) within three times it.
std::string error_verdict(double median, double p90, double level) {
  if (!std::isfinite(median)) return "no result";
  if (median > 2.0 * level)
    return fmt::format("differs: the median is {:.1f} times the paper's level", median / level);
  if (p90 > 3.0 * level)
    return fmt::format(
        "partly agrees: typical errors match, but one in ten exceeds {:.2f} ({:.1f} times the "
        "paper's level)",
        p90, p90 / level);
  return "agrees: same magnitude";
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
      "- Windows: R_w/2R = {} on tangent grids (counting rule '{}'), at the stages {}.\n", ratios,
      to_string(c.measure.rule), stages);
  return lines;
}

std::string macro_line(const std::vector<ModelResult>& results, TestParams::Kind test) {
  std::vector<double> e, nu, peak, sigma_t;
  for (const ModelResult& r : results)
    if (r.available) {
      e.push_back(r.youngs_modulus);
      nu.push_back(r.poisson_ratio);
      peak.push_back(r.peak_stress);
      sigma_t.push_back(r.tensile_strength);
    }
  if (e.empty()) return {};
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  if (test == TestParams::Kind::brazilian)
    return fmt::format("- Macro response: Brazilian tensile strength 2F/(pi D t) = {:.2f} MPa.\n",
                       median(sigma_t) * 1e-6);
  return fmt::format(
      "- Macro response (median over the models, fractured samples): E = {:.1f} GPa, nu = {:.3f}, "
      "peak "
      "stress {:.1f} MPa.\n",
      median(e) * 1e-9, median(nu), median(peak) * 1e-6);
}

std::vector<std::string> arrangements_of(const std::vector<ModelResult>& results) {
  std::vector<std::string> out;
  for (const ModelResult& r : results)
    if (std::find(out.begin(), out.end(), r.model->arrangement) == out.end())
      out.push_back(r.model->arrangement);
  return out;
}

void crack_comparison(std::string& md, nlohmann::json& summary, const StudyOutcome& o) {
  const StudyPlan& plan = *o.plan;
  const PaperReference& ref =
      plan.kind == StudyKind::single_crack ? paper_single_crack() : paper_double_crack();
  md += fmt::format("## Results beside the paper ({})\n\n", ref.figure);
  md += fmt::format(
      "At the stage '{}' (the inserted cracks are the ground truth). Optimal window: the largest "
      "R_w/2R whose "
      "error stays within {:g} of the smallest window's (tolerance criterion, "
      "docs/coordination.md); the knee "
      "of the curve is given too.\n\n",
      plan.stage_names.front(), plan.base.measure.tolerance);
  md +=
      "| arrangement | models | error, R_w/2R < 1: median / 90 % / max | paper | verdict | merged "
      "below 1 | optimal R_w/2R | knee | paper | verdict |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json stats = nlohmann::json::object();
  for (const std::string& a : arrangements_of(o.results)) {
    const StageStatistics s = stage_statistics(o.results, 0, a);
    stats[a] = to_json(s);
    md +=
        fmt::format("| {} | {} | {} / {} / {} | {} | {} | {} | {} | {} | {:g}-{:g} | {} |\n", a,
                    s.models, num(s.error_median, 3), num(s.error_p90, 3), num(s.error_max, 3),
                    ref.error_text, error_verdict(s.error_median, s.error_p90, ref.error_level),
                    s.models_merged, range_text(s.optimal_min, s.optimal_max),
                    range_text(s.knee_min, s.knee_max), ref.optimal_min, ref.optimal_max,
                    range_verdict(s.optimal_min, s.optimal_max, ref.optimal_min, ref.optimal_max));
  }
  summary["statistics"] = stats;
  md +=
      "\n*Merged below 1*: models in which two true cracks are read as one component in some "
      "window with "
      "R_w/2R < 1; the error of such a window is about 0.5 (two cracks, one length). Closely "
      "spaced pairs (stacked, "
      "0.2 L apart) merge first: the paper also finds the largest errors for stacked cracks, and "
      "attributes them to "
      "stress shielding.\n";
  summary["paper"] = {{"error_level", ref.error_level},
                      {"optimal_min", ref.optimal_min},
                      {"optimal_max", ref.optimal_max}};
  md += "\n";
  if (plan.stage_names.size() > 1) {
    md +=
        "### Every measurement stage\n\n| stage | error, R_w/2R < 1: median / 90 % | optimal "
        "R_w/2R |\n|---|---|---|\n";
    nlohmann::json by_stage = nlohmann::json::object();
    for (std::size_t k = 0; k < plan.stage_names.size(); ++k) {
      const StageStatistics s = stage_statistics(o.results, k);
      by_stage[plan.stage_names[k]] = to_json(s);
      md += fmt::format("| {} | {} / {} | {} |\n", plan.stage_names[k], num(s.error_median, 3),
                        num(s.error_p90, 3), range_text(s.optimal_min, s.optimal_max));
    }
    summary["stages"] = by_stage;
    md +=
        "\nAfter loading, bonds broken by the test (mostly at the crack tips) lower the "
        "coordination numbers too, so "
        "the cracks read from the maps are the grown cracks: their error against the inserted "
        "length measures the "
        "growth as much as the method.\n\n";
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
  md += fmt::format("| optimal R_w/2R (tolerance / knee) | {:.1f} / {:.1f} | {} |\n",
                    c.optimal_tolerance, c.optimal_knee, ref.optimal_text);
  for (std::size_t k = 0; k < c.ratios.size(); ++k)
    if (std::abs(c.ratios[k] - c.optimal_tolerance) < 1e-9)
      md += fmt::format(
          "| at the optimum: cracks found / merged / missed traces / false positives | {} / {} / "
          "{} / {} | |\n",
          c.cracks[k], c.merged[k], c.missed[k], c.false_positives[k]);
  const double best = c.best_ratio();
  md += fmt::format("| window with the smallest error | {:.1f} (error {}) | |\n", best,
                    num(c.error_at(best), 3));
  if (o.guideline)
    md += fmt::format("| guideline (`demdfn recommend`, median trace L/2R = {:.1f}) | {:.2f} | |\n",
                      o.guideline->length_ratio, o.guideline->window_ratio);
  if (plan.kind == StudyKind::case_2)
    md += fmt::format("| Brazilian tensile strength | {:.1f} MPa | |\n", r.tensile_strength * 1e-6);
  md += fmt::format("| peak stress / force mismatch before the peak | {:.1f} MPa / {:.1f} % | |\n",
                    r.peak_stress * 1e-6, 100.0 * r.force_mismatch);
  // Within one window step (0.1) of the paper's value counts as agreement.
  const auto verdict = [&](double x) {
    return range_verdict(x, x, ref.optimal_min - 0.1, ref.optimal_max + 0.1);
  };
  md += fmt::format(
      "\nOptimal window (tolerance criterion) {:.1f}: {}. Smallest error at {:.1f}: {}. (Paper: "
      "{}; within one "
      "window step of 0.1 counts as agreement.)\n\n",
      c.optimal_tolerance, verdict(c.optimal_tolerance), best, verdict(best), ref.optimal_text);
  summary["best_ratio"] = best;
  summary["optimal_ratio"] = c.optimal_tolerance;
  summary["optimal_ratio_knee"] = c.optimal_knee;
  summary["matrix_value"] = c.matrix_value;
  summary["errors"] = c.errors;
  summary["ratios"] = c.ratios;
  if (o.guideline) summary["guideline"] = to_json(*o.guideline);
}

void models_table(std::string& md, const StudyOutcome& o) {
  md +=
      "## Models\n\n| model | L/2R | dip (deg) | optimal R_w/2R | error at smallest / optimal | "
      "peak (MPa) | bond breaks | "
      "outcome | time (s) |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ModelResult& r : o.results) {
    if (!r.available) {
      md += fmt::format(
          "| {} | | | | | | | {} ({}) | {:.1f} |\n", r.model->name, name_of(r.status.outcome),
          r.status.error.empty() ? "missing " + r.missing : r.status.error, r.status.seconds);
      continue;
    }
    const SweepCurve& c = r.curves.front();
    md += fmt::format(
        "| [{}](models/{}/) | {:.0f} | {:g} | {:.1f} | {} / {} | {:.1f} | {} | {} | {:.1f} |\n",
        r.model->name, r.model->name, r.model->length > 0 ? r.length_ratio() : 0.0,
        r.model->dip_deg, c.optimal_tolerance, num(c.errors.front(), 3),
        num(c.error_at(c.optimal_tolerance), 3), r.peak_stress * 1e-6, r.cracks,
        name_of(r.status.outcome), r.wall_seconds);
  }
  md += "\n";
}

}  // namespace

void write_study_report(StudyOutcome& o) {
  const StudyPlan& plan = *o.plan;
  std::string md =
      fmt::format("# demdfn study {}{}\n\n", name_of(plan.kind), plan.quick ? " (quick)" : "");
  md += fmt::format(
      "{} models ({} computed, {} resumed, {} already done, {} failed) in {:.0f} s.\n\n",
      o.results.size(), count_outcomes(o.results, ModelOutcome::computed),
      count_outcomes(o.results, ModelOutcome::resumed),
      count_outcomes(o.results, ModelOutcome::reused),
      count_outcomes(o.results, ModelOutcome::failed), o.wall_seconds);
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
      const StageStatistics st = stage_statistics(o.results, 0);
      headline = fmt::format("error (R_w/2R < 1) median {}, optimal R_w/2R {}",
                             num(st.error_median, 3), range_text(st.optimal_min, st.optimal_max));
      paper = fmt::format("{}; {}", ref.error_text, ref.optimal_text);
    } else {
      const PaperReference& ref =
          o.plan->kind == StudyKind::case_1 ? paper_case_1() : paper_case_2();
      headline = s.contains("optimal_ratio")
                     ? fmt::format("optimal R_w/2R {:.1f}", s["optimal_ratio"].get<double>())
                     : std::string("no result");
      paper = ref.optimal_text;
    }
    md += fmt::format("| {} | {} | {} | {} | [{}/REPORT.md]({}/REPORT.md) |\n", name,
                      o.results.size(), headline, paper, folder, folder);
    summary["studies"][name] = s;
  }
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
