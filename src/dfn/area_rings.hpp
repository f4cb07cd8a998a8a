// A mapped target area from the rings of its polygons (GeoJSON, Shapefile, GeoPackage): the
// simplest Domain that is exactly that region. One axis-aligned four-corner ring is a
// rectangle; one regular polygon of at least 16 vertices (all within 1 % of their mean
// distance from the centroid, as demdfn writes circles) is a circle; anything else
// (several polygons, holes, any outline) is a polygon domain.
#pragma once
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

// Throws demdfn::Error (from Domain::polygon) for a ring without area.
Domain domain_from_rings(std::vector<std::vector<Vec2>> rings);

// A domain as GIS polygons: each part is an exterior ring (counter-clockwise) followed by its
// holes (clockwise), as GeoJSON and OGR want them. A ring inside an even number of others is
// an exterior; a hole belongs to the smallest exterior around it. Rectangles and circles give
// one part (a circle as a 128-gon).
std::vector<std::vector<std::vector<Vec2>>> polygon_parts(const Domain& domain);

}  // namespace demdfn
