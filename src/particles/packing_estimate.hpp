// How many disks a packing will hold, known before it is built: the lattice's area per disk
// (hexagonal 2 sqrt(3) r^2, square 4 r^2) or the polydisperse packing's target solid fraction
// over the mean disk area. Regular counts are upper bounds (disks cut by the boundary are
// not placed); the polydisperse count is the one the packing uses.
#pragma once
#include <cstddef>

#include "particles/packing_params.hpp"

namespace demdfn {

// The sample's area (m^2): W x H, or pi D^2 / 4.
double sample_area(const SampleParams& sample);

// The number of disks of a polydisperse packing (radii uniform in [r_min, r_max] with mean
// `mean_radius`, r_max / r_min = ratio) filling `area` at its target solid fraction.
std::size_t polydisperse_count(double area, double mean_radius, double ratio);

struct PackingEstimate {
  double particles = 0.0;           // as a double: an absurd sample gives 1e300, not overflow
  double links_per_particle = 0.0;  // bonds (or touching pairs) per disk in the bulk
};
PackingEstimate estimate_packing(const SampleParams& sample, const PackingParams& packing);

}  // namespace demdfn
