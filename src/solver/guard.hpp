// Divergence guard: stops a run that produced non-finite values, moves disks by a large
// fraction of their radius in one step, or whose energy grows without work input, with a
// message naming the step, the particle and the likely cause.
#pragma once
#include <cstdint>

#include "solver/model.hpp"

namespace demdfn {

class DivergenceGuard {
 public:
  // Throws demdfn::Error when the model diverged: a non-finite state, a disk moving more than
  // half its radius in the last step, or mechanical energy above twice the reference energy
  // plus the boundary work and still growing. The reference is the energy at the first check
  // (after forces exist, so energy stored in initial overlaps is counted).
  void check(const Model& model);

 private:
  bool has_reference_ = false;
  double reference_energy_ = 0.0;
  double reference_work_ = 0.0;
  double previous_excess_ = 0.0;
};

}  // namespace demdfn
