#include "solver/runner.hpp"

#include <algorithm>
#include <chrono>

#include "solver/guard.hpp"

namespace demdfn {

RunStatus run_model(Model& model, const RunSchedule& schedule, const RunCallbacks& cb) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const std::uint64_t first_step = model.step_count;
  auto last_report = start;
  DivergenceGuard guard;
  const std::uint64_t guard_every = std::max<std::uint64_t>(1, schedule.guard_interval);
  auto every = [](std::uint64_t step, std::uint64_t interval) {
    return interval > 0 && step % interval == 0;
  };

  auto progress = [&]() {
    RunProgress p;
    p.step = model.step_count;
    p.target = schedule.target_step;
    p.simulated_time = model.time;
    p.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
    const double done = static_cast<double>(model.step_count - first_step);
    p.steps_per_second = p.wall_seconds > 0.0 ? done / p.wall_seconds : 0.0;
    const double left = static_cast<double>(schedule.target_step -
                                            std::min(schedule.target_step, model.step_count));
    p.eta_seconds = p.steps_per_second > 0.0 ? left / p.steps_per_second : 0.0;
    p.unbalanced_force_ratio = model.unbalanced_force_ratio();
    p.cracks = model.cracks.size();
    if (cb.status) p.status = cb.status();
    return p;
  };

  if (cb.on_frame && model.step_count == 0) cb.on_frame(model);
  bool ended_early = false;
  while (model.step_count < schedule.target_step) {
    if (cb.stop_requested && cb.stop_requested()) {
      if (cb.on_checkpoint) cb.on_checkpoint(model);
      if (cb.on_progress) cb.on_progress(progress());
      return RunStatus::stopped;
    }
    model.step();
    const std::uint64_t s = model.step_count;
    if (every(s, guard_every)) guard.check(model);
    if (cb.after_step && cb.after_step(model)) ended_early = true;
    const bool last = ended_early || s == schedule.target_step;
    if (last) guard.check(model);
    if (cb.on_frame && every(s, schedule.frame_interval) && !last) cb.on_frame(model);
    if (cb.on_checkpoint && every(s, schedule.checkpoint_interval) && !last)
      cb.on_checkpoint(model);
    if (cb.on_progress) {
      bool due = last;
      if (schedule.progress_interval > 0) {
        due = due || every(s, schedule.progress_interval);
      } else if ((s & 63u) == 0) {  // look at the clock only now and then
        const auto now = clock::now();
        if (now - last_report >= std::chrono::seconds(1)) {
          due = true;
          last_report = now;
        }
      }
      if (due) cb.on_progress(progress());
    }
    if (ended_early) break;
  }
  if (cb.on_frame && model.step_count > 0) cb.on_frame(model);
  return RunStatus::finished;
}

}  // namespace demdfn
