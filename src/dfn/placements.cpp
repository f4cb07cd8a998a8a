// Deterministic fracture placements (single, double cracks, explicit lists).
#include "dfn/placements.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace demdfn {
namespace {

void check_length(double length, const char* what) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw Error(fmt::format("{}: crack length {} must be positive and finite", what, length));
}

void check_finite(double v, const char* what, const char* name) {
  if (!std::isfinite(v)) throw Error(fmt::format("{}: {} must be a finite number", what, name));
}

}  // namespace

const char* to_string(DoubleArrangement a) {
  switch (a) {
    case DoubleArrangement::distant:
      return "distant";
    case DoubleArrangement::collinear:
      return "collinear";
    case DoubleArrangement::stacked:
      return "stacked";
  }
  return "unknown";
}

DoubleArrangement parse_double_arrangement(const std::string& name) {
  if (name == "distant") return DoubleArrangement::distant;
  if (name == "collinear") return DoubleArrangement::collinear;
  if (name == "stacked") return DoubleArrangement::stacked;
  throw Error(
      fmt::format("unknown double-crack arrangement '{}': expected one of distant, "
                  "collinear, stacked",
                  name));
}

FractureSet single_crack(const SingleCrackParams& p, const Domain& domain, std::int64_t first_id,
                         std::int32_t set) {
  check_length(p.length, "single crack");
  check_finite(p.dip_deg, "single crack", "dip");
  const Vec2 c = p.centre.value_or(domain.middle());
  check_finite(c.x + c.y, "single crack", "centre");
  FractureSet out;
  out.domain = domain;
  out.fractures.push_back(make_segment_fracture(c, p.length, p.dip_deg, first_id, set));
  return out;
}

FractureSet double_cracks(const DoubleCrackParams& p, const Domain& domain, std::int64_t first_id,
                          std::int32_t set) {
  check_length(p.length, "double cracks");
  check_finite(p.dip_deg, "double cracks", "dip");
  const Vec2 c = p.centre.value_or(domain.middle());
  check_finite(c.x + c.y, "double cracks", "centre");
  const double a = p.dip_deg * std::numbers::pi / 180.0;
  const Vec2 t{std::cos(a), std::sin(a)}, n{-std::sin(a), std::cos(a)};
  const double L = p.length;
  Vec2 c1, c2;
  switch (p.arrangement) {
    case DoubleArrangement::collinear: {
      const double g = p.gap.value_or(kDefaultCollinearGap * L);
      if (!(g >= 0.0) || !std::isfinite(g))
        throw Error(
            fmt::format("double cracks (collinear): gap {} must be >= 0 (0: tips touch)", g));
      c1 = c - (0.5 * (L + g)) * t;
      c2 = c + (0.5 * (L + g)) * t;
      break;
    }
    case DoubleArrangement::stacked: {
      const double s = p.spacing.value_or(kDefaultStackedSpacing * L);
      const double o = p.offset.value_or(kDefaultStackedOffset);
      if (!(s > 0.0) || !std::isfinite(s))
        throw Error(fmt::format("double cracks (stacked): spacing {} must be positive", s));
      if (!(std::abs(o) < L))
        throw Error(
            fmt::format("double cracks (stacked): offset {} must be smaller than the "
                        "crack length {} in magnitude so that the cracks overlap in "
                        "projection",
                        o, L));
      c1 = c - (0.5 * s) * n - (0.5 * o) * t;
      c2 = c + (0.5 * s) * n + (0.5 * o) * t;
      break;
    }
    case DoubleArrangement::distant: {
      const double bn = p.normal_separation.value_or(kDefaultDistantNormal * domain.size());
      const double at = p.along_separation.value_or(kDefaultDistantAlong * domain.size());
      if (!(bn >= 0.0) || !(at >= 0.0) || !std::isfinite(bn + at))
        throw Error("double cracks (distant): separations must be >= 0 and finite");
      if (bn == 0.0 && at < L)
        throw Error(
            "double cracks (distant): the cracks overlap; give a normal separation > 0 "
            "or an along-crack separation >= the length");
      c1 = c - (0.5 * at) * t - (0.5 * bn) * n;
      c2 = c + (0.5 * at) * t + (0.5 * bn) * n;
      break;
    }
  }
  FractureSet out;
  out.domain = domain;
  out.fractures.push_back(make_segment_fracture(c1, L, p.dip_deg, first_id, set));
  out.fractures.push_back(make_segment_fracture(c2, L, p.dip_deg, first_id + 1, set));
  return out;
}

FractureSet explicit_segments(const std::vector<std::array<double, 4>>& segments,
                              std::int64_t first_id, std::int32_t set) {
  FractureSet out;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& s = segments[k];
    for (double v : s)
      if (!std::isfinite(v))
        throw Error(fmt::format("explicit segment {}: coordinates must be finite", k));
    if (s[0] == s[2] && s[1] == s[3])
      throw Error(
          fmt::format("explicit segment {}: both end points are ({}, {}); a fracture "
                      "needs positive length",
                      k, s[0], s[1]));
    Fracture f;
    f.id = first_id + static_cast<std::int64_t>(k);
    f.set = set;
    f.points = {Vec2{s[0], s[1]}, Vec2{s[2], s[3]}};
    out.fractures.push_back(std::move(f));
  }
  return out;
}

}  // namespace demdfn
