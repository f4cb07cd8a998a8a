// Runs a model for a number of steps with the divergence guard, periodic frames (for VTK
// writers) and progress reports. Output formats live in io/; this file only schedules.
#pragma once
#include <cstdint>
#include <functional>

#include "solver/model.hpp"

namespace demdfn {

struct RunProgress {
  std::uint64_t step = 0;        // steps done in this run
  std::uint64_t total = 0;       // steps asked for
  double simulated_time = 0.0;   // model clock, s
  double wall_seconds = 0.0;     // since the run started
  double steps_per_second = 0.0;
  double eta_seconds = 0.0;
  double unbalanced_force_ratio = 0.0;
  std::size_t cracks = 0;
};

struct RunSchedule {
  std::uint64_t steps = 0;
  std::uint64_t guard_interval = 100;
  std::uint64_t frame_interval = 0;     // 0: first and last frame only
  std::uint64_t progress_interval = 0;  // 0: about once a second
};

struct RunCallbacks {
  std::function<void(const Model&)> on_frame;
  std::function<void(const RunProgress&)> on_progress;
};

// Throws demdfn::Error (from the guard) when the model diverges.
void run_model(Model& model, const RunSchedule& schedule, const RunCallbacks& callbacks);

}  // namespace demdfn
