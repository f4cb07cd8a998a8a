// Builds a ready-to-run Model from validated parameters: packing, disks, bonds, walls, grips,
// contact lists and the time step.
#pragma once
#include <cstddef>

#include "solver/model.hpp"
#include "solver/model_params.hpp"

namespace demdfn {

struct BuildReport {
  double critical_time_step = 0.0;  // s, before the safety factor
  std::size_t critical_particle = 0;
  bool critical_rotational = false;
  bool automatic_time_step = true;
  double density_scaling_factor = 1.0;  // largest mass factor applied (1: none)
};

Model build_model(const ModelParams& params, BuildReport* report = nullptr);

// Marks the disks whose centres lie in each grip band as fixed, moving at the grip velocity.
void apply_grips(Model& model, const std::vector<GripParams>& grips);

}  // namespace demdfn
