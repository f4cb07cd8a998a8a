// Points closer than a tolerance taken as one: the clusters of the "within `tol`" relation
// (transitively), as the topology's nodes and the chaining of trace ends need them.
#pragma once
#include <cstddef>
#include <vector>

#include "core/vec2.hpp"

namespace demdfn {

// For each point, the lowest index of its cluster. tol = 0 joins equal points only.
std::vector<std::size_t> cluster_points(const std::vector<Vec2>& points, double tol);

}  // namespace demdfn
