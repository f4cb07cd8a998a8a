// Regular packings of disks in a rectangle W x H (lower-left corner at the origin) or in a disc
// of diameter D (centred at (D/2, D/2)): hexagonal and square lattices. The polydisperse
// packing needs the solver to relax it: solver/relaxed_packing.hpp.
#pragma once
#include <cstdint>
#include <vector>

#include "particles/packing_params.hpp"

namespace demdfn {

struct Packing {
  std::vector<double> x, y, r;
  std::size_t size() const { return x.size(); }
};

// Regular lattices: every disk of radius `radius` lies wholly inside the sample.
Packing hexagonal_packing(const SampleParams& sample, double radius);
Packing square_packing(const SampleParams& sample, double radius);
// Sample extent (the disc's diameter for both) and the check that one disk of radius r fits.
double sample_width(const SampleParams& sample);
double sample_height(const SampleParams& sample);
void require_room(const SampleParams& sample, double r);

}  // namespace demdfn
