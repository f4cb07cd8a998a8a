// Crack-to-fracture matching, per-crack and whole-DFN length errors, JSON output.
#include "inversion/crack_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dfn/segment_geometry.hpp"

namespace demdfn {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double polyline_distance(Vec2 p, const Fracture& f) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s + 1 < f.points.size(); ++s)
    d = std::min(d, point_segment_distance(p, f.points[s], f.points[s + 1]));
  return d;
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}
}  // namespace

const char* to_string(MatchStatus status) {
  switch (status) {
    case MatchStatus::matched:
      return "matched";
    case MatchStatus::split:
      return "split";
    case MatchStatus::merged:
      return "merged";
    case MatchStatus::missed:
      return "missed";
  }
  return "?";
}

InversionResult match_cracks(std::vector<ExtractedCrack> cracks, const RasterGeometry& raster,
                             const FractureSet& truth, const MatchOptions& options) {
  InversionResult r;
  r.cracks = std::move(cracks);
  const double dist = options.match_distance > 0.0 ? options.match_distance : raster.spacing;
  r.crack_matches.resize(r.cracks.size());
  r.fractures.resize(truth.size());
  for (std::size_t f = 0; f < truth.size(); ++f) {
    FractureMatch& fm = r.fractures[f];
    fm.fracture = f;
    fm.id = truth.fractures[f].id;
    fm.true_length = truth.fractures[f].length();
    fm.true_angle_deg = truth.fractures[f].orientation_deg();
    r.true_total_length += fm.true_length;
  }
  for (std::size_t c = 0; c < r.cracks.size(); ++c)
    for (std::size_t f = 0; f < truth.size(); ++f) {
      std::size_t close = 0;
      for (std::size_t k : r.cracks[c].cells)
        close += polyline_distance({raster.cx(k), raster.cy(k)}, truth.fractures[f]) <= dist;
      const double need = std::max(
          1.0, std::ceil(options.min_fraction * static_cast<double>(r.cracks[c].cells.size())));
      const bool near = static_cast<double>(close) >= need;
      if (near) {
        r.crack_matches[c].fractures.push_back(f);
        r.crack_matches[c].fracture_ids.push_back(truth.fractures[f].id);
        r.fractures[f].cracks.push_back(c);
      }
    }
  for (std::size_t c = 0; c < r.cracks.size(); ++c) {
    const CrackMatch& cm = r.crack_matches[c];
    if (cm.fractures.empty()) r.false_positives.push_back(c);
    if (cm.fractures.size() > 1) r.merged_cracks.push_back(c);
    if (!cm.fractures.empty()) r.estimated_total_length += r.cracks[c].length;
  }
  double error_sum = 0.0;
  std::size_t error_count = 0;
  for (FractureMatch& fm : r.fractures) {
    bool merged = false;
    double est = 0.0;
    for (std::size_t c : fm.cracks) {
      merged = merged || r.crack_matches[c].fractures.size() > 1;
      est += r.cracks[c].length;
    }
    if (fm.cracks.empty()) {
      fm.status = MatchStatus::missed;
      r.missed_ids.push_back(fm.id);
    } else if (merged) {
      fm.status = MatchStatus::merged;
      r.merged_ids.push_back(fm.id);
    } else {
      fm.status = fm.cracks.size() == 1 ? MatchStatus::matched : MatchStatus::split;
    }
    if (fm.status == MatchStatus::matched || fm.status == MatchStatus::split) {
      fm.estimated_length = est;
      fm.error = std::abs(est - fm.true_length) / fm.true_length;
      error_sum += fm.error;
      ++error_count;
    } else {
      fm.estimated_length = fm.error = kNaN;
    }
  }
  for (std::size_t c = 0; c < r.cracks.size(); ++c) {
    CrackMatch& cm = r.crack_matches[c];
    cm.error = kNaN;
    if (cm.fractures.size() == 1) {
      const FractureMatch& fm = r.fractures[cm.fractures[0]];
      if (fm.status == MatchStatus::matched) cm.error = fm.error;
    }
  }
  r.dfn_error = r.true_total_length > 0.0
                    ? std::abs(r.estimated_total_length - r.true_total_length) / r.true_total_length
                    : kNaN;
  r.mean_crack_error = error_count ? error_sum / static_cast<double>(error_count) : kNaN;
  return r;
}

nlohmann::json inversion_json(const InversionResult& r) {
  nlohmann::json j;
  nlohmann::json cracks = nlohmann::json::array();
  for (std::size_t c = 0; c < r.cracks.size(); ++c) {
    const ExtractedCrack& k = r.cracks[c];
    cracks.push_back({{"index", c},
                      {"length_m", k.length},
                      {"angle_deg", k.angle_deg},
                      {"x", k.centroid.x},
                      {"y", k.centroid.y},
                      {"area_m2", k.area},
                      {"cells", k.cells.size()},
                      {"end_a", {k.end_a.x, k.end_a.y}},
                      {"end_b", {k.end_b.x, k.end_b.y}},
                      {"fracture_ids", r.crack_matches[c].fracture_ids},
                      {"relative_length_error", finite_or_null(r.crack_matches[c].error)}});
  }
  nlohmann::json fractures = nlohmann::json::array();
  for (const FractureMatch& f : r.fractures)
    fractures.push_back({{"id", f.id},
                         {"true_length_m", f.true_length},
                         {"true_angle_deg", f.true_angle_deg},
                         {"status", to_string(f.status)},
                         {"cracks", f.cracks},
                         {"estimated_length_m", finite_or_null(f.estimated_length)},
                         {"relative_length_error", finite_or_null(f.error)}});
  j["cracks"] = std::move(cracks);
  j["fractures"] = std::move(fractures);
  j["merged_fracture_ids"] = r.merged_ids;
  j["merged_cracks"] = r.merged_cracks;
  j["missed_fracture_ids"] = r.missed_ids;
  j["false_positive_cracks"] = r.false_positives;
  j["true_total_length_m"] = r.true_total_length;
  j["estimated_total_length_m"] = r.estimated_total_length;
  j["dfn_relative_length_error"] = finite_or_null(r.dfn_error);
  j["mean_crack_relative_length_error"] = finite_or_null(r.mean_crack_error);
  return j;
}

}  // namespace demdfn
