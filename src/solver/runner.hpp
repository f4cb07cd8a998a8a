// Runs a model up to a target step with the divergence guard, periodic frames (for VTK
// writers), progress reports, periodic checkpoints and a stop request (signal or wall-clock
// limit). Output formats live in io/; this file only schedules. Schedules are keyed on the
// model's own step counter, so a resumed run writes the same frames at the same steps.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "solver/model.hpp"

namespace demdfn {

struct RunProgress {
  std::uint64_t step = 0;       // model step counter
  std::uint64_t target = 0;     // step the run ends at
  double simulated_time = 0.0;  // model clock, s
  double wall_seconds = 0.0;    // since this invocation started
  double steps_per_second = 0.0;
  double eta_seconds = 0.0;
  double unbalanced_force_ratio = 0.0;
  std::size_t cracks = 0;
  std::string status;  // extra text from RunCallbacks::status (e.g. a test's strain and stress)
};

struct RunSchedule {
  std::uint64_t target_step = 0;
  std::uint64_t guard_interval = 100;
  std::uint64_t frame_interval = 0;       // 0: first and last frame only
  std::uint64_t progress_interval = 0;    // 0: about once a second
  std::uint64_t checkpoint_interval = 0;  // 0: only when stopped
};

struct RunCallbacks {
  std::function<void(const Model&)> on_frame;
  std::function<void(const RunProgress&)> on_progress;
  std::function<void(const Model&)> on_checkpoint;
  std::function<bool()> stop_requested;  // polled every step; cheap
  // Called after every step; returning true ends the run (e.g. a test's stop criterion).
  std::function<bool(Model&)> after_step;
  std::function<std::string()> status;  // appended to progress reports
};

enum class RunStatus { finished, stopped };

// Throws demdfn::Error (from the guard) when the model diverges. A stop request writes a
// checkpoint (when on_checkpoint is set) and returns RunStatus::stopped.
RunStatus run_model(Model& model, const RunSchedule& schedule, const RunCallbacks& callbacks);

}  // namespace demdfn
