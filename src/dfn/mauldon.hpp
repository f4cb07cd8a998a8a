// Mauldon (2001) circular scan-window estimators of a trace map:
//   P21 = m / (4 r),  P20 = n / (2 pi r^2),  mean trace length = (pi r / 2) (m / n),
// where n is the number of trace end points inside the circle (two per trace: its first and
// last points, never interior polyline vertices) and m the number of intersections of the
// traces with the circle. A point is inside when |p - c| < r strictly; m counts the changes
// between inside and outside along each polyline (segment_circle_crossings), so a trace
// tangent to the circle or ending on it is counted consistently. Every circle must lie inside
// the mapped area: traces beyond the map's edge would be missing and bias the estimates.
#pragma once
#include <cstddef>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

struct MauldonCircle {
  Vec2 centre;
  double radius = 0.0;
};

struct MauldonEstimate {
  MauldonCircle circle;
  std::size_t ends_inside = 0;    // n
  std::size_t intersections = 0;  // m
  double p21 = 0.0;
  double p20 = 0.0;
  double mean_length = 0.0;  // NaN when n = 0
  bool mean_length_defined = false;
};

// Estimates for each circle. Throws demdfn::Error for a non-positive radius or a circle
// not inside `area`.
std::vector<MauldonEstimate> mauldon_estimates(const FractureSet& set,
                                               const std::vector<MauldonCircle>& circles,
                                               const Domain& area);
MauldonEstimate mauldon_estimate(const FractureSet& set, const MauldonCircle& circle,
                                 const Domain& area);

}  // namespace demdfn
