// Builds a ready-to-run Model from validated parameters: packing, disks, bonds, walls, grips,
// then what the caller inserts (fractures) and adds around the sample (a test's platens or
// grips), contact lists and the time step. The model comes out finished: nothing is patched
// afterwards.
#pragma once
#include <cstddef>
#include <functional>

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

// What the layers above the solver add to a model before its first step, in this order:
// `insert` changes the sample (coupling/: fractures remove bonds and make joint pairs),
// `boundary` adds what loads it (lab/: a test's platens or grips). Either may be empty.
struct BuildSteps {
  std::function<void(Model&)> insert;
  std::function<void(Model&)> boundary;
};

// The time step: solver.time_step when given (with density scaling: the masses scaled on the
// sample as packed), else solver.safety x the critical step of the finished model, its
// boundary included. Fractures inserted without a boundary step leave the intact sample's
// step (the critical step is found once the boundary is known).
Model build_model(const ModelParams& params, BuildReport* report = nullptr,
                  const BuildSteps& steps = {});

// Marks the disks whose centres lie in each grip band as fixed, moving at the grip velocity.
void apply_grips(Model& model, const std::vector<GripParams>& grips);

}  // namespace demdfn
