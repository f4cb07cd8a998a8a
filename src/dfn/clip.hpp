// Truncation of fractures at a domain boundary (rectangle, circle or polygon). A segment keeps
// at most one piece of a rectangle or a circle (they are convex) and possibly several of a
// polygon; a polyline may leave and re-enter, giving several pieces.
#pragma once
#include <array>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

// Parameter interval [t0, t1] of the segment ab inside the closed domain; false if none.
// A polygon gives the hull of its intervals: use segment_intervals for those.
bool clip_segment(Vec2 a, Vec2 b, const Domain& domain, double& t0, double& t1);

// Parameter intervals [t0, t1] of the segment ab inside the closed domain, ascending and
// disjoint (at most one for a rectangle or a circle).
std::vector<std::array<double, 2>> segment_intervals(Vec2 a, Vec2 b, const Domain& domain);

// Pieces of `f` inside the domain (zero-length pieces dropped). Every piece keeps the set,
// aperture and name of `f`; the first keeps its id, further pieces get `next_id++`.
std::vector<Fracture> clip_fracture(const Fracture& f, const Domain& domain, std::int64_t& next_id);

// Length of the part of `f` inside the domain.
double length_inside(const Fracture& f, const Domain& domain);

// Truncates every fracture of the set at `domain` and sets it as the set's domain.
// Fractures entirely outside are dropped. New ids for extra pieces start after the largest id.
FractureSet clip_to_domain(const FractureSet& set, const Domain& domain);

}  // namespace demdfn
