// Truncation of fractures at a domain boundary (rectangle or circle). Both shapes are convex,
// so each segment keeps at most one piece; a polyline may leave and re-enter, giving several.
#pragma once
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

// Parameter interval [t0, t1] of the segment ab inside the closed domain; false if none.
bool clip_segment(Vec2 a, Vec2 b, const Domain& domain, double& t0, double& t1);

// Pieces of `f` inside the domain (zero-length pieces dropped). Every piece keeps the set,
// aperture and name of `f`; the first keeps its id, further pieces get `next_id++`.
std::vector<Fracture> clip_fracture(const Fracture& f, const Domain& domain, std::int64_t& next_id);

// Length of the part of `f` inside the domain.
double length_inside(const Fracture& f, const Domain& domain);

// Truncates every fracture of the set at `domain` and sets it as the set's domain.
// Fractures entirely outside are dropped. New ids for extra pieces start after the largest id.
FractureSet clip_to_domain(const FractureSet& set, const Domain& domain);

}  // namespace demdfn
