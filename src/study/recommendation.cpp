#include "study/recommendation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "core/error.hpp"
#include "dfn/text_input.hpp"

namespace demdfn {

namespace {

// The table writes a missing value as nan.
double parse_value(std::string_view text, const std::string& where) {
  double v = 0.0;
  if (parse_number(text, v)) return v;
  if (text == "nan" || text == "NaN") return std::nan("");
  throw Error(fmt::format("{}: expected a number, got '{}'", where, text));
}

}  // namespace

std::vector<OptimalWindowRow> parse_optimal_windows(const std::string& text,
                                                    const std::string& source) {
  const std::vector<TextLine> lines = split_lines(text);
  if (lines.empty()) throw Error(fmt::format("{}: empty table", source));
  const std::vector<CsvField> header = split_csv_fields(lines[0].text);
  const std::vector<std::string> needed{"model",          "arrangement",     "length_m",
                                        "dip_deg",        "radius_m",        "L_over_2R",
                                        "stage",          "optimal_ratio",   "optimal_ratio_knee",
                                        "error_smallest", "error_at_optimal"};
  std::map<std::string, std::size_t, std::less<>> column;
  for (std::size_t k = 0; k < header.size(); ++k) column[std::string(header[k].text)] = k;
  for (const std::string& name : needed)
    if (!column.count(name))
      throw Error(
          fmt::format("{}: line 1: missing column '{}' (an optimal_windows.csv of demdfn study)",
                      source, name));
  std::vector<OptimalWindowRow> rows;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const TextLine& line = lines[l];
    if (trim(line.text).empty()) continue;
    const std::vector<CsvField> f = split_csv_fields(line.text);
    if (f.size() != header.size())
      throw Error(fmt::format("{}: line {}: expected {} fields, got {}", source, line.number,
                              header.size(), f.size()));
    const auto index_of = [&](const char* name) { return column.find(name)->second; };
    const auto text_of = [&](const char* name) { return std::string(f[index_of(name)].text); };
    const auto num = [&](const char* name) {
      const std::size_t c = index_of(name);
      return parse_value(
          f[c].text, fmt::format("{}: line {}, column {} ({})", source, line.number, c + 1, name));
    };
    OptimalWindowRow r;
    r.model = text_of("model");
    r.arrangement = text_of("arrangement");
    r.stage = text_of("stage");
    r.length = num("length_m");
    r.dip_deg = num("dip_deg");
    r.radius = num("radius_m");
    r.length_ratio = num("L_over_2R");
    r.optimal_ratio = num("optimal_ratio");
    r.knee_ratio = num("optimal_ratio_knee");
    r.error_smallest = num("error_smallest");
    r.error_at_optimal = num("error_at_optimal");
    // Columns of tables with error statistics; older tables have none.
    const auto optional_num = [&](const char* name, double otherwise) {
      return column.count(name) ? num(name) : otherwise;
    };
    r.optimal_lo = optional_num("optimal_ratio_lo", r.optimal_ratio);
    r.optimal_hi = optional_num("optimal_ratio_hi", r.optimal_ratio);
    r.censored = optional_num("optimal_censored", 0.0) != 0.0;
    r.windows_at_optimal = optional_num("windows_at_optimal", std::nan(""));
    r.member_visits_at_optimal = optional_num("member_visits_at_optimal", std::nan(""));
    rows.push_back(std::move(r));
  }
  return rows;
}

std::vector<OptimalWindowRow> read_optimal_windows(const std::string& path) {
  return parse_optimal_windows(read_text_file(path, "window table file"), path);
}

Recommendation recommend_window(const std::vector<OptimalWindowRow>& table,
                                const RecommendationQuery& q) {
  if (!(q.particle_radius > 0.0))
    throw Error(fmt::format("--particle-radius: expected a positive length (m), got {}",
                            q.particle_radius));
  if (!(q.crack_length > 0.0))
    throw Error(
        fmt::format("--crack-length: expected a positive length (m), got {}", q.crack_length));
  Recommendation rec;
  rec.query = q;
  rec.length_ratio = q.crack_length / (2.0 * q.particle_radius);
  std::vector<std::string> arrangements;
  for (const OptimalWindowRow& r : table)
    if (std::find(arrangements.begin(), arrangements.end(), r.arrangement) == arrangements.end())
      arrangements.push_back(r.arrangement);
  std::vector<OptimalWindowRow> rows;
  for (const OptimalWindowRow& r : table)
    if (r.arrangement == q.arrangement && std::isfinite(r.optimal_ratio)) rows.push_back(r);
  if (rows.empty()) {
    std::string have;
    for (const std::string& a : arrangements) have += (have.empty() ? "" : ", ") + a;
    throw Error(fmt::format("--arrangement {}: the table has no results for it; it has: {}",
                            q.arrangement, have.empty() ? "nothing" : have));
  }
  rec.stage = q.stage.empty() ? rows.front().stage : q.stage;
  std::erase_if(rows, [&](const OptimalWindowRow& r) { return r.stage != rec.stage; });
  if (rows.empty())
    throw Error(fmt::format("--stage {}: the table has no results at this stage", rec.stage));

  std::map<double, std::vector<OptimalWindowRow>> by_dip;
  for (const OptimalWindowRow& r : rows) by_dip[r.dip_deg].push_back(r);
  for (auto& [dip, group] : by_dip) {
    std::sort(group.begin(), group.end(),
              [](const auto& a, const auto& b) { return a.length_ratio < b.length_ratio; });
    DipEstimate e;
    e.dip_deg = dip;
    const double x = rec.length_ratio;
    if (x <= group.front().length_ratio || x >= group.back().length_ratio) {
      const OptimalWindowRow& end = x <= group.front().length_ratio ? group.front() : group.back();
      e.ratio = end.optimal_ratio;
      e.ratio_lo = end.optimal_lo;
      e.ratio_hi = end.optimal_hi;
      e.censored = end.censored;
      e.extrapolated = std::abs(x - end.length_ratio) > 1e-9 * end.length_ratio;
      e.evidence = {end};
    } else {
      std::size_t k = 1;
      while (group[k].length_ratio < x) ++k;
      const OptimalWindowRow &a = group[k - 1], &b = group[k];
      const double t = (x - a.length_ratio) / (b.length_ratio - a.length_ratio);
      e.ratio = a.optimal_ratio + t * (b.optimal_ratio - a.optimal_ratio);
      e.ratio_lo = a.optimal_lo + t * (b.optimal_lo - a.optimal_lo);
      e.ratio_hi = a.optimal_hi + t * (b.optimal_hi - a.optimal_hi);
      e.censored = a.censored || b.censored;
      e.evidence = {a, b};
    }
    rec.dips.push_back(std::move(e));
  }
  if (q.dip_deg) {
    const auto nearest =
        std::min_element(rec.dips.begin(), rec.dips.end(), [&](const auto& a, const auto& b) {
          return std::abs(a.dip_deg - *q.dip_deg) < std::abs(b.dip_deg - *q.dip_deg);
        });
    rec.window_ratio = nearest->ratio;
    rec.window_ratio_lo = nearest->ratio_lo;
    rec.window_ratio_hi = nearest->ratio_hi;
    rec.censored = nearest->censored;
    rec.basis =
        fmt::format("the {} results at dip {:g} deg (nearest to {:g} deg), interpolated in L/2R",
                    q.arrangement, nearest->dip_deg, *q.dip_deg);
  } else {
    const auto low =
        std::min_element(rec.dips.begin(), rec.dips.end(),
                         [](const auto& a, const auto& b) { return a.ratio < b.ratio; });
    rec.window_ratio = low->ratio;
    rec.censored = low->censored;
    // The interval of the smallest of several values: from the smallest lower end to the
    // smallest upper end.
    rec.window_ratio_lo = rec.window_ratio_hi = std::numeric_limits<double>::infinity();
    for (const DipEstimate& d : rec.dips) {
      rec.window_ratio_lo = std::min(rec.window_ratio_lo, d.ratio_lo);
      rec.window_ratio_hi = std::min(rec.window_ratio_hi, d.ratio_hi);
    }
    rec.basis = fmt::format(
        "the smallest over the {} dip angles of the {} results (dip {:g} deg), interpolated in "
        "L/2R: within tolerance for any orientation",
        rec.dips.size(), q.arrangement, low->dip_deg);
  }
  rec.window_radius = rec.window_ratio * 2.0 * q.particle_radius;
  return rec;
}

nlohmann::json to_json(const Recommendation& r) {
  nlohmann::json dips = nlohmann::json::array();
  for (const DipEstimate& d : r.dips) {
    nlohmann::json ev = nlohmann::json::array();
    for (const OptimalWindowRow& row : d.evidence)
      ev.push_back({{"model", row.model},
                    {"L_over_2R", row.length_ratio},
                    {"optimal_ratio", row.optimal_ratio},
                    {"error_smallest", row.error_smallest},
                    {"error_at_optimal", row.error_at_optimal}});
    dips.push_back({{"dip_deg", d.dip_deg},
                    {"ratio", d.ratio},
                    {"ratio_interval", {d.ratio_lo, d.ratio_hi}},
                    {"censored", d.censored},
                    {"extrapolated", d.extrapolated},
                    {"evidence", ev}});
  }
  return {{"particle_radius_m", r.query.particle_radius},
          {"crack_length_m", r.query.crack_length},
          {"arrangement", r.query.arrangement},
          {"L_over_2R", r.length_ratio},
          {"stage", r.stage},
          {"window_ratio", r.window_ratio},
          {"window_ratio_interval", {r.window_ratio_lo, r.window_ratio_hi}},
          {"censored", r.censored},
          {"windows_per_square_metre", 1.0 / (4.0 * r.window_radius * r.window_radius)},
          {"window_radius_m", r.window_radius},
          {"window_spacing_m", 2.0 * r.window_radius},
          {"basis", r.basis},
          {"dips", dips}};
}

std::string describe(const Recommendation& r) {
  // A tangent grid has one window per (2 R_w)^2; a window of R_w/2R = x holds about
  // pi x^2 * 4 R^2 / (2 sqrt(3) R^2) = 3.63 x^2 disks of a hexagonal packing.
  const double per_cm2 = 1e-4 / (4.0 * r.window_radius * r.window_radius);
  const double members =
      std::numbers::pi * 4.0 * r.window_ratio * r.window_ratio / (2.0 * std::sqrt(3.0));
  std::string out = fmt::format(
      "recommended window: R_w/2R = {:.2f}{} (interval {:.2f}-{:.2f}), R_w = {:.4g} m (windows "
      "{:.4g} m apart on a tangent grid)\n"
      "cost of a map: {:.3g} windows per cm^2 of sample, about {:.1f} disks in each (hexagonal "
      "packing), so {:.3g} member visits per cm^2\n"
      "for R = {:.4g} m, L = {:.4g} m (L/2R = {:.1f}), {} arrangement, stage '{}'\n"
      "basis: {}\n",
      r.window_ratio, r.censored ? " or larger" : "", r.window_ratio_lo, r.window_ratio_hi,
      r.window_radius, 2.0 * r.window_radius, per_cm2, members, per_cm2 * members,
      r.query.particle_radius, r.query.crack_length, r.length_ratio, r.query.arrangement, r.stage,
      r.basis);
  if (r.censored)
    out +=
        "censored: in the study the largest window swept kept the error within tolerance, so "
        "the optimum is this size or larger\n";
  out += "evidence (optimal R_w/2R by dip angle):\n";
  for (const DipEstimate& d : r.dips) {
    std::string rows;
    for (const OptimalWindowRow& e : d.evidence)
      rows += fmt::format("{}{} (L/2R {:.0f}: {:.2f}{} [{:.2f}-{:.2f}], error {:.3f} -> {:.3f}{})",
                          rows.empty() ? "" : "; ", e.model, e.length_ratio, e.optimal_ratio,
                          e.censored ? "+" : "", e.optimal_lo, e.optimal_hi, e.error_smallest,
                          e.error_at_optimal,
                          std::isfinite(e.windows_at_optimal)
                              ? fmt::format(", {:.0f} windows", e.windows_at_optimal)
                              : std::string());
    out += fmt::format("  dip {:>4g} deg: {:.2f} [{:.2f}-{:.2f}]{}  from {}\n", d.dip_deg, d.ratio,
                       d.ratio_lo, d.ratio_hi,
                       d.extrapolated ? " (outside the studied L/2R: nearest value)" : "", rows);
  }
  return out;
}

}  // namespace demdfn
