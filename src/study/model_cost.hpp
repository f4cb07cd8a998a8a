// The study queue's estimate of a model's run time (run_model_queue starts the longest first,
// so that no core idles at the end): disks times the steps the model is expected to take.
// Only the order matters, and only between models of similar material.
#pragma once
#include "config/config.hpp"

namespace demdfn {

// Disks: the sample's area over the area of a disk of the packing's radius (about 1.1 of
// a hexagonal packing's, the same for every model of a packing).
double estimated_disks(const Config& c);

// Steps: for a laboratory test, the strain it runs to (where it usually ends, by the test's
// kind, or its max_strain where smaller) over the strain per step (strain rate times a time
// step proportional to the radius), plus equilibration and half the ramp; at most
// solver.steps. Without a test, solver.steps.
double estimated_steps(const Config& c);

// estimated_disks * estimated_steps.
double estimated_cost(const Config& c);

}  // namespace demdfn
