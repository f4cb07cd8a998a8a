// JSON and text renderings of fracture-set statistics.
#include "dfn/statistics_report.hpp"

#include <fmt/core.h>

#include <cmath>
#include <nlohmann/json.hpp>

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
  if (d.shape == Domain::Shape::rectangle)
    return {{"shape", "rectangle"}, {"x0", d.x0}, {"y0", d.y0},
            {"x1", d.x1},           {"y1", d.y1}, {"area", d.area()}};
  return {{"shape", "circle"},
          {"centre", {d.centre.x, d.centre.y}},
          {"radius", d.radius},
          {"area", d.area()}};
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
  const Topology& t = st.topology;
  j["topology"] = {{"i_nodes", t.i_nodes},
                   {"y_nodes", t.y_nodes},
                   {"x_nodes", t.x_nodes},
                   {"overlaps", t.overlaps},
                   {"branches", t.branches},
                   {"connections_per_line", t.connections_per_line},
                   {"connections_per_branch", t.connections_per_branch}};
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
  o += fmt::format("nodes: I {}  Y {}  X {}  (connections per line {:.4g}, per branch {:.4g})\n",
                   t.i_nodes, t.y_nodes, t.x_nodes, t.connections_per_line,
                   t.connections_per_branch);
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
