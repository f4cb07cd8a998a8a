// Chaining: traces that meet end to end at a point where nothing else meets are one fracture
// digitised in pieces (FracPaQ files with one straight segment per row, GIS maps split at
// every vertex). Such points are degree-2 nodes that Sanderson & Nixon's classes do not have;
// joining the pieces removes them.
#pragma once
#include <cstddef>
#include <optional>

#include "dfn/fracture.hpp"

namespace demdfn {

struct ChainResult {
  FractureSet set;
  std::size_t joins = 0;
};

// Joins, at every point where exactly two trace ends of one set meet (within `tolerance`), no
// third trace passes within `tolerance` and which is not within `tolerance` of the area's
// boundary, the two traces into one. A chain keeps the id, set, aperture and name of its
// first piece (lowest index); pieces of different sets are not joined. A chain closing on
// itself stays open at its first piece's start.
ChainResult chain_traces(const FractureSet& set, double tolerance,
                         const std::optional<Domain>& area = std::nullopt);

}  // namespace demdfn
