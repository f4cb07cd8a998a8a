// Douglas-Peucker simplification of polylines (Douglas & Peucker 1973): keeps the two end
// points and, recursively, the point farthest from the chord while it is farther than the
// tolerance. Every dropped point lies within `tolerance` of the simplified polyline. A closed
// polyline (first point == last point) is first split at the point farthest from its start.
#pragma once
#include <vector>

#include "core/vec2.hpp"

namespace demdfn {

std::vector<Vec2> simplify_douglas_peucker(const std::vector<Vec2>& points, double tolerance);

// Largest distance from a point of `points` to the polyline `simplified`.
double max_deviation(const std::vector<Vec2>& points, const std::vector<Vec2>& simplified);

}  // namespace demdfn
