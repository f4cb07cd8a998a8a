// Matching extracted cracks to the true fractures and the length errors (SPEC section 6).
//   link         component c and fracture f are linked when at least a fraction
//                `min_fraction` (default 1/3, and at least one cell) of c's cell centres
//                lie within match_distance of f's polyline (default: one raster spacing,
//                since a cracked window's centre lies within R_w plus a link length of the
//                fracture and R_w = spacing / 2 by default). The fraction keeps a crack that
//                only touches another one where they cross from being linked to it;
//   status of f  matched  exactly one linked component, linked to f alone;
//                split    two or more linked components, each linked to f alone
//                         (estimated length: their sum);
//                merged   a linked component is also linked to another fracture: no
//                         per-crack error (NaN), f is listed under `merged`;
//                missed   no linked component;
//   false positive: a component linked to no fracture.
//   per-crack error  |L_est - L_true| / L_true for matched and split fractures;
//   DFN error        |sum of the lengths of the components linked to any fracture
//                     - sum of the true lengths| / sum of the true lengths (a merged
//                     component counts once, a missed fracture contributes 0, false
//                     positives are left out and reported);
//   mean crack error mean of the per-crack errors (NaN when none).
#pragma once
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dfn/fracture.hpp"
#include "inversion/crack_extraction.hpp"

namespace demdfn {

enum class MatchStatus { matched, split, merged, missed };
const char* to_string(MatchStatus status);

struct MatchOptions {
  double match_distance = 0.0;      // m; 0: one raster spacing
  double min_fraction = 1.0 / 3.0;  // of the component's cells near the fracture
};

struct FractureMatch {
  std::size_t fracture = 0;  // index in the set
  std::int64_t id = 0;
  double true_length = 0.0, true_angle_deg = 0.0;
  MatchStatus status = MatchStatus::missed;
  std::vector<std::size_t> cracks;  // indices into InversionResult::cracks
  double estimated_length = 0.0;    // NaN when merged or missed
  double error = 0.0;               // NaN when merged or missed
};

struct CrackMatch {
  std::vector<std::size_t> fractures;  // indices in the set
  std::vector<std::int64_t> fracture_ids;
  double error = 0.0;  // vs its single fracture when that fracture is `matched`, else NaN
};

struct InversionResult {
  std::vector<ExtractedCrack> cracks;
  std::vector<CrackMatch> crack_matches;                    // parallel to cracks
  std::vector<FractureMatch> fractures;                     // one per true fracture
  std::vector<std::int64_t> merged_ids, missed_ids;         // fracture ids
  std::vector<std::size_t> merged_cracks, false_positives;  // crack indices
  double dfn_error = 0.0;
  double mean_crack_error = 0.0;
  double true_total_length = 0.0, estimated_total_length = 0.0;
};

InversionResult match_cracks(std::vector<ExtractedCrack> cracks, const RasterGeometry& raster,
                             const FractureSet& truth, const MatchOptions& options = {});

// JSON of an inversion (docs/coordination.md lists the keys).
nlohmann::json inversion_json(const InversionResult& result);

}  // namespace demdfn
