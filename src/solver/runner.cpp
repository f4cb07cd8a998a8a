#include "solver/runner.hpp"

#include <algorithm>
#include <chrono>

#include "solver/guard.hpp"

namespace demdfn {

void run_model(Model& model, const RunSchedule& schedule, const RunCallbacks& callbacks) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  auto last_report = start;
  DivergenceGuard guard;
  const std::uint64_t guard_every = std::max<std::uint64_t>(1, schedule.guard_interval);

  auto progress = [&](std::uint64_t done) {
    RunProgress p;
    p.step = done;
    p.total = schedule.steps;
    p.simulated_time = model.time;
    p.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
    p.steps_per_second = p.wall_seconds > 0.0 ? static_cast<double>(done) / p.wall_seconds : 0.0;
    p.eta_seconds = p.steps_per_second > 0.0
                        ? static_cast<double>(schedule.steps - done) / p.steps_per_second
                        : 0.0;
    p.unbalanced_force_ratio = model.unbalanced_force_ratio();
    p.cracks = model.cracks.size();
    return p;
  };

  if (callbacks.on_frame) callbacks.on_frame(model);
  for (std::uint64_t done = 1; done <= schedule.steps; ++done) {
    model.step();
    if (done % guard_every == 0 || done == schedule.steps) guard.check(model);
    const bool last = done == schedule.steps;
    if (callbacks.on_frame && schedule.frame_interval > 0 && done % schedule.frame_interval == 0 && !last)
      callbacks.on_frame(model);
    if (callbacks.on_progress) {
      bool due = last;
      if (schedule.progress_interval > 0) {
        due = due || done % schedule.progress_interval == 0;
      } else if ((done & 63u) == 0) {  // look at the clock only now and then
        const auto now = clock::now();
        if (now - last_report >= std::chrono::seconds(1)) {
          due = true;
          last_report = now;
        }
      }
      if (due) callbacks.on_progress(progress(done));
    }
  }
  if (callbacks.on_frame && schedule.steps > 0) callbacks.on_frame(model);
}

}  // namespace demdfn
