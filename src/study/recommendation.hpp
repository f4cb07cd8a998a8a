// The practical answer of Xu et al. (2021): which measurement-window radius to use for a given
// particle radius R and crack length L. It is read off a table of optimal windows produced by
// the crack studies (optimal_windows.csv of `demdfn study single-crack|double-crack|paper`;
// demdfn ships the one of its paper study, data/optimal_windows.csv):
//   x = L / 2R; for each dip angle of the chosen arrangement, the optimal R_w/2R of that dip's
//   models is interpolated linearly in L/2R (held constant beyond the studied range, and
//   flagged); the recommendation is the smallest of these over the dips (a window that stays
//   within the error tolerance whatever the crack's orientation), or the nearest dip's value
//   when a dip is given. R_w = (R_w/2R) * 2R.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace demdfn {

struct OptimalWindowRow {
  std::string model, arrangement, stage;
  double length = 0.0, dip_deg = 0.0, radius = 0.0, length_ratio = 0.0;
  double optimal_ratio = 0.0, knee_ratio = 0.0, error_smallest = 0.0, error_at_optimal = 0.0;
  // The optimum's bootstrap interval (tables without it: the optimum itself), whether it was
  // censored (the largest window swept), and the cost of one map at the optimum in the study's
  // sample (NaN when the table does not say).
  double optimal_lo = 0.0, optimal_hi = 0.0;
  bool censored = false;
  double windows_at_optimal = 0.0, member_visits_at_optimal = 0.0;
};

// Reads an optimal_windows.csv (file name in messages as `source`). Throws demdfn::Error naming
// the line and column for a malformed table.
std::vector<OptimalWindowRow> parse_optimal_windows(const std::string& text,
                                                    const std::string& source);
std::vector<OptimalWindowRow> read_optimal_windows(const std::string& path);
// The table shipped with demdfn (from its paper study), compiled into the program.
std::vector<OptimalWindowRow> shipped_optimal_windows();
const char* shipped_table_name();

struct RecommendationQuery {
  double particle_radius = 0.0;  // R, m
  double crack_length = 0.0;     // L, m
  std::string arrangement = "single";
  std::optional<double> dip_deg;
  std::string stage;  // empty: the table's first stage
};

struct DipEstimate {
  double dip_deg = 0.0;
  double ratio = 0.0;                      // interpolated optimal R_w/2R
  double ratio_lo = 0.0, ratio_hi = 0.0;   // its interval, interpolated alike
  bool censored = false;                   // an evidence row's optimum is censored
  bool extrapolated = false;               // L/2R outside this dip's rows: the nearest end's value
  std::vector<OptimalWindowRow> evidence;  // the rows interpolated between
};

struct Recommendation {
  RecommendationQuery query;
  double length_ratio = 0.0;                            // L/2R
  double window_ratio = 0.0;                            // recommended R_w/2R
  double window_ratio_lo = 0.0, window_ratio_hi = 0.0;  // its interval
  bool censored = false;       // "at least": the evidence's optimum is the largest window swept
  double window_radius = 0.0;  // R_w, m
  std::string stage;
  std::vector<DipEstimate> dips;  // every dip considered
  std::string basis;              // one sentence: how the value was chosen
};

// Throws demdfn::Error for non-positive inputs or when the table has no rows for the
// arrangement (listing those it has).
Recommendation recommend_window(const std::vector<OptimalWindowRow>& table,
                                const RecommendationQuery& query);
nlohmann::json to_json(const Recommendation& r);
std::string describe(const Recommendation& r);  // a few lines for the terminal

}  // namespace demdfn
