// Deterministic fracture placements: a single crack, the three double-crack arrangements of
// Zhao et al. (2016) used by Xu et al. (2021), and explicit lists of segments.
//
// Angles: dip in degrees from the x axis, counter-clockwise positive. For a crack of dip
// theta, t = (cos theta, sin theta) is its direction and n = (-sin theta, cos theta) its normal.
// Defaults (L = crack length, D = domain size: smaller side of a rectangle, or diameter): the
// constants below, the one place of them (the [[dfn]] descriptors' docs and the command line's
// help print them):
//   collinear: the two cracks lie on one line through the centre, tips separated by a gap
//              g = kDefaultCollinearGap L (centres at c -/+ (L + g)/2 t);
//   stacked:   parallel cracks offset along n by a spacing s = kDefaultStackedSpacing L,
//              shifted along t by an offset o = kDefaultStackedOffset (fully overlapping in
//              projection; |o| < L is required);
//   distant:   centres at c -/+ (a/2 t + b/2 n) with a normal separation
//              b = kDefaultDistantNormal D and an along-crack separation
//              a = kDefaultDistantAlong D, far enough apart not to interact.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

inline constexpr double kDefaultCollinearGap = 0.2;    // g / L
inline constexpr double kDefaultStackedSpacing = 0.2;  // s / L
inline constexpr double kDefaultStackedOffset = 0.0;   // o, m
inline constexpr double kDefaultDistantNormal = 0.5;   // b / D
inline constexpr double kDefaultDistantAlong = 0.25;   // a / D

struct SingleCrackParams {
  double length = 0.0;
  double dip_deg = 0.0;
  std::optional<Vec2> centre;  // default: the middle of the domain

  bool operator==(const SingleCrackParams&) const = default;
};

enum class DoubleArrangement { distant, collinear, stacked };
const char* to_string(DoubleArrangement a);
// Parses "distant" | "collinear" | "stacked"; throws demdfn::Error otherwise.
DoubleArrangement parse_double_arrangement(const std::string& name);

struct DoubleCrackParams {
  DoubleArrangement arrangement = DoubleArrangement::collinear;
  double length = 0.0;  // each crack
  double dip_deg = 0.0;
  std::optional<Vec2> centre;               // middle of the pair; default: middle of the domain
  std::optional<double> gap;                // collinear tip gap
  std::optional<double> spacing;            // stacked normal spacing
  std::optional<double> offset;             // stacked shift along the crack of the second crack
  std::optional<double> normal_separation;  // distant
  std::optional<double> along_separation;   // distant

  bool operator==(const DoubleCrackParams&) const = default;
};

// One straight crack (id first_id, set `set`).
FractureSet single_crack(const SingleCrackParams& p, const Domain& domain,
                         std::int64_t first_id = 0, std::int32_t set = 0);

// Two straight cracks (ids first_id and first_id + 1).
FractureSet double_cracks(const DoubleCrackParams& p, const Domain& domain,
                          std::int64_t first_id = 0, std::int32_t set = 0);

// One straight fracture per {x1, y1, x2, y2}; ids first_id, first_id + 1, ...
FractureSet explicit_segments(const std::vector<std::array<double, 4>>& segments,
                              std::int64_t first_id = 0, std::int32_t set = 0);

}  // namespace demdfn
