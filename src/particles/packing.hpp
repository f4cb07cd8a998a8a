// Packings of disks in a rectangle W x H (lower-left corner at the origin) or in a disc of
// diameter D (centred at (D/2, D/2)): regular hexagonal, regular square, and polydisperse
// random dense (seeded radius expansion with frictionless relaxation).
#pragma once
#include <cstdint>
#include <vector>

#include "io/config.hpp"

namespace demdfn {

struct Packing {
  std::vector<double> x, y, r;
  std::size_t size() const { return x.size(); }
};

// Regular lattices: every disk of radius `radius` lies wholly inside the sample.
Packing hexagonal_packing(const SampleConfig& sample, double radius);
Packing square_packing(const SampleConfig& sample, double radius);
// Random dense packing with radii uniform in [r_min, r_max], r_max/r_min = ratio and mean
// radius `mean_radius`; reproducible for a given seed (and any thread count).
Packing polydisperse_packing(const SampleConfig& sample, double mean_radius, double ratio,
                             std::uint64_t seed);

Packing make_packing(const SampleConfig& sample, const PackingConfig& packing);

}  // namespace demdfn
