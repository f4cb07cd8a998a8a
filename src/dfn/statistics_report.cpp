// JSON and text renderings of fracture-set statistics.
#include "dfn/statistics_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "dfn/domain_json.hpp"

namespace demdfn {
namespace {

using json = nlohmann::json;

json number_or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json summary(const SummaryStats& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"sd", s.sd},
          {"min", s.min},     {"max", s.max},   {"median", s.median}};
}

json hist(const Histogram& h) {
  return {{"edges", h.edges}, {"counts", h.counts}, {"weights", h.weights}};
}

json domain_json(const Domain& d) {
  json j = domain_to_json(d);
  j["area"] = d.area();
  return j;
}

json fit_json(const std::optional<LengthFits>& f) {
  if (!f) return nullptr;
  auto comparison = [](const ModelComparison& c) {
    return json{{"ratio", c.ratio}, {"p", c.p_value}};
  };
  return {{"count", f->count},
          {"tail", f->tail},
          {"x_min", f->x_min},
          {"cut_fraction", f->cut_fraction},
          {"power_law",
           {{"alpha", f->power_law.alpha},
            {"sigma", f->power_law.sigma},
            {"loglikelihood", f->power_law.loglikelihood},
            {"ks_distance", f->power_law.ks_distance}}},
          {"lognormal",
           {{"mu", f->lognormal.mu},
            {"sigma", f->lognormal.sigma},
            {"loglikelihood", f->lognormal.loglikelihood},
            {"ks_distance", f->lognormal.ks_distance}}},
          {"exponential",
           {{"lambda", f->exponential.lambda},
            {"loglikelihood", f->exponential.loglikelihood},
            {"ks_distance", f->exponential.ks_distance}}},
          {"power_law_vs_lognormal", comparison(f->power_law_vs_lognormal)},
          {"power_law_vs_exponential", comparison(f->power_law_vs_exponential)},
          {"lognormal_vs_exponential", comparison(f->lognormal_vs_exponential)}};
}

json topology_json(const Topology& t) {
  json degrees = json::object();
  for (const auto& [d, n] : t.nodes_by_degree) degrees[std::to_string(d)] = n;
  json types = json::object();
  for (std::size_t k = 0; k < kBranchTypes; ++k)
    types[to_string(static_cast<BranchType>(k))] = t.branch_counts[k];
  return {{"tolerance", t.tolerance},
          {"traces", t.traces.size()},
          {"traces_dropped", t.traces_dropped},
          {"chained_joins", t.chained_joins},
          {"i_nodes", t.i_nodes},
          {"y_nodes", t.y_nodes},
          {"x_nodes", t.x_nodes},
          {"e_nodes", t.e_nodes},
          {"v_nodes", t.v_nodes},
          {"nodes_by_degree", degrees},
          {"snapped_ends", t.snapped_ends},
          {"trimmed_overshoots", t.trimmed_overshoots},
          {"overlaps", t.overlaps},
          {"branches", t.branches.size()},
          {"branch_types", types},
          {"traces_from_nodes", t.traces_from_nodes},
          {"branches_from_nodes", t.branches_from_nodes},
          {"connections_per_line", t.connections_per_line},
          {"connections_per_branch", t.connections_per_branch}};
}

}  // namespace

std::string statistics_json(const DfnStatistics& st, const std::vector<MauldonEstimate>& circles) {
  json j;
  j["area"] = domain_json(st.area);
  j["area_source"] = st.area_source;
  j["fractures_total"] = st.fractures_total;
  j["segments_total"] = st.segments_total;
  j["fractures_in_area"] = st.fractures_in_area;
  j["midpoints_in_area"] = st.midpoints_in_area;
  j["length_in_area"] = st.length_in_area;
  j["p20"] = st.p20;
  j["p21"] = st.p21;
  j["length"] = summary(st.length);
  j["orientation_deg"] = summary(st.orientation);
  j["orientation_circular_mean_deg"] = st.orientation_circular_mean;
  j["orientation_circular_sd_deg"] = st.orientation_circular_sd;
  j["orientation_resultant"] = st.orientation_resultant;
  j["length_histogram"] = hist(st.length_histogram);
  j["orientation_histogram"] = hist(st.orientation_histogram);
  j["p20_nodes"] = st.p20_nodes;
  j["b20"] = st.b20;
  j["b21"] = st.b21;
  j["trace_length"] = summary(st.trace_length);
  j["branch_length"] = summary(st.branch_length);
  j["trace_length_fit"] = fit_json(st.trace_length_fit);
  j["branch_length_fit"] = fit_json(st.branch_length_fit);
  j["topology"] = topology_json(st.topology);
  json mc = json::array();
  for (const auto& e : circles)
    mc.push_back({{"centre", {e.circle.centre.x, e.circle.centre.y}},
                  {"radius", e.circle.radius},
                  {"ends_inside", e.ends_inside},
                  {"intersections", e.intersections},
                  {"p21", e.p21},
                  {"p20", e.p20},
                  {"mean_length", number_or_null(e.mean_length)}});
  j["mauldon"] = mc;
  return j.dump(1) + "\n";
}

std::string statistics_text(const DfnStatistics& st, const std::vector<MauldonEstimate>& circles) {
  std::string o;
  o += fmt::format("area: {} ({}), {:.6g} square units\n", st.area.describe(), st.area_source,
                   st.area.area());
  o += fmt::format(
      "fractures: {} in the set ({} segments), {} reaching into the area, {} "
      "midpoints inside\n",
      st.fractures_total, st.segments_total, st.fractures_in_area, st.midpoints_in_area);
  o += fmt::format("P20 = {:.6g}  P21 = {:.6g}  (length inside {:.6g})\n", st.p20, st.p21,
                   st.length_in_area);
  o += fmt::format("length: mean {:.6g} sd {:.6g} min {:.6g} median {:.6g} max {:.6g}\n",
                   st.length.mean, st.length.sd, st.length.min, st.length.median, st.length.max);
  o += fmt::format(
      "orientation (deg, [0, 180)): mean {:.4g} sd {:.4g} min {:.4g} max {:.4g}; "
      "axial circular mean {:.4g} sd {:.4g}\n",
      st.orientation.mean, st.orientation.sd, st.orientation.min, st.orientation.max,
      st.orientation_circular_mean, st.orientation_circular_sd);
  const Topology& t = st.topology;
  o += fmt::format(
      "nodes: I {}  Y {}  X {}  E {}  (connections per line {:.4g}, per branch {:.4g}; "
      "tolerance {:.3g})\n",
      t.i_nodes, t.y_nodes, t.x_nodes, t.e_nodes, t.connections_per_line, t.connections_per_branch,
      t.tolerance);
  std::string types;
  for (std::size_t k = 0; k < kBranchTypes; ++k)
    types += fmt::format("{}{} {}", k ? ", " : "", to_string(static_cast<BranchType>(k)),
                         t.branch_counts[k]);
  o += fmt::format("branches: {} ({}); P20 from nodes {:.6g}, B20 {:.6g}, B21 {:.6g}\n",
                   t.branches.size(), types, st.p20_nodes, st.b20, st.b21);
  for (const auto& [what, fit] :
       {std::pair{"trace", &st.trace_length_fit}, std::pair{"branch", &st.branch_length_fit}})
    if (*fit)
      o += fmt::format(
          "{} lengths above {:.4g} ({} of {}): power law alpha {:.3g} (D {:.2g}), lognormal mu "
          "{:.3g} sigma {:.3g} (D {:.2g}), exponential lambda {:.3g} (D {:.2g})\n",
          what, (*fit)->x_min, (*fit)->tail, (*fit)->count, (*fit)->power_law.alpha,
          (*fit)->power_law.ks_distance, (*fit)->lognormal.mu, (*fit)->lognormal.sigma,
          (*fit)->lognormal.ks_distance, (*fit)->exponential.lambda,
          (*fit)->exponential.ks_distance);
  if (t.v_nodes)
    o += fmt::format(
        "note: {} points where two traces meet end to end (degree 2, no I/Y/X class); give "
        "--chain to join them into single traces\n",
        t.v_nodes);
  for (const auto& e : circles)
    o += fmt::format(
        "Mauldon circle ({}, {}) r {}: n = {} ends, m = {} intersections -> P21 = "
        "{:.6g}, P20 = {:.6g}, mean length = {}\n",
        e.circle.centre.x, e.circle.centre.y, e.circle.radius, e.ends_inside, e.intersections,
        e.p21, e.p20,
        e.mean_length_defined ? fmt::format("{:.6g}", e.mean_length)
                              : std::string("undefined (n = 0)"));
  return o;
}

}  // namespace demdfn
