// Polydisperse random dense packings: radii uniform in [r_min, r_max], placed at random and
// grown from half size while the solver relaxes them without friction inside confining walls
// (seeded; the same disks for any thread count). And make_packing, which builds the packing a
// PackingParams names (regular lattices: particles/packing.hpp).
#pragma once
#include <cstdint>

#include "particles/packing.hpp"
#include "particles/packing_params.hpp"

namespace demdfn {

// Random dense packing with radii uniform in [r_min, r_max], r_max/r_min = ratio and mean
// radius `mean_radius`; reproducible for a given seed (and any thread count).
Packing polydisperse_packing(const SampleParams& sample, double mean_radius, double ratio,
                             std::uint64_t seed);

Packing make_packing(const SampleParams& sample, const PackingParams& packing);

}  // namespace demdfn
