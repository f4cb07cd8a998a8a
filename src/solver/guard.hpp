// Divergence guard: stops a run that produced non-finite values, moves disks by a large
// fraction of their radius in one step, or whose energy grows without work input, with a
// message naming the step, the particle and the likely cause.
#pragma once
#include <cstdint>

#include "solver/model.hpp"

namespace demdfn {

class DivergenceGuard {
 public:
  explicit DivergenceGuard(const Model& model);
  // Throws demdfn::Error when the model diverged. Cheap checks (finite state, step size)
  // after every call; the energy balance is checked too.
  void check(const Model& model);

 private:
  double initial_energy_ = 0.0;
  double previous_excess_ = 0.0;
};

}  // namespace demdfn
