// What `demdfn run` would refuse, found before any model is built, so that `demdfn validate`
// answers for the run and a run stops before it allocates:
//   - the model's size (solver/model_estimate.hpp) against the memory limit, and its work
//     (disks x solver.steps) against kMaxParticleSteps (core/step_limits.hpp);
//   - walls and grips against the sample: a wall must touch the sample or come within one
//     particle diameter (2 r_max) of it; a grip band must overlap the region where disk
//     centres lie (at least r_max inside the sample's edge). A band thinner than a row of
//     disks may still hold none, which the run reports when it builds the model;
//   - a test against the shape: tension grips (2 x test.grip_thickness mean diameters each)
//     must leave part of the sample's height free;
//   - with `fractures`: every [[dfn]] entry is built as the run builds it (files read and
//     parsed, images read and traced, Baecher networks drawn), and each must leave at least
//     one fracture in the sample.
// Every problem throws demdfn::Error naming the config and the key.
#pragma once
#include <cstddef>
#include <string>

#include "config/config.hpp"
#include "solver/model_estimate.hpp"

namespace demdfn {

struct RunCheck {
  ModelEstimate model;
  std::size_t fractures = 0;  // with `fractures`: in the sample, over all [[dfn]] entries
};

RunCheck check_run(const Config& config, bool fractures);

// `demdfn validate FILE`: the config read and checked as `run` checks it (with fractures).
RunCheck validate_config_file(const std::string& path);

}  // namespace demdfn
