// Crack aperture along each inserted fracture during a run, from its joint pairs.
// For a joint pair with insertion branch vector b0 = x_j - x_i split into a normal part
// d0 = b0 . n and a tangential part s0 = b0 . t (n the fracture normal stored at insertion,
// t = (n.y, -n.x) its direction), and the current branch vector b:
//   opening = sigma (b . n) - |d0|         (> 0: the faces moved apart across the plane)
//   slip    = sigma (b . t - s0)           (relative displacement along the plane)
// with sigma = sign(d0) (+1 when d0 = 0), so that the sign does not depend on which disk of
// the pair is i. The fracture plane is the one at insertion (small-strain measure).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coupling/fracture_coupling.hpp"

namespace demdfn {

struct FractureAperture {
  std::int64_t id = 0;
  std::size_t pairs = 0;
  double mean_opening = 0.0, max_opening = 0.0, min_opening = 0.0;
  double mean_slip = 0.0, max_abs_slip = 0.0;
};

struct ApertureReport {
  std::vector<FractureAperture> fractures;  // one per fracture of the coupling report
  std::vector<double> opening, slip;        // per joint pair, in CouplingReport order
  double mean_opening = 0.0;                // over all joint pairs
  double max_opening = 0.0;
};

// Same result for any number of threads (per-pair slots, fixed-order sums).
ApertureReport measure_apertures(const Model& model, const CouplingReport& coupling);

}  // namespace demdfn
