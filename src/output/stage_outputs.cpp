#include "output/stage_outputs.hpp"

#include <fmt/format.h>

#include "inversion/stage_measurement.hpp"
#include "inversion/window_sweep.hpp"
#include "io/json_file.hpp"
#include "measure/contact_counting.hpp"
#include "output/map_outputs.hpp"
#include "output/sweep_outputs.hpp"

namespace demdfn {

void write_stage_measurements(const std::filesystem::path& dir, const StateView& state,
                              const Domain& sample, const FractureSet& fractures,
                              const MeasureParams& mc, const std::string& name) {
  if (mc.window_ratios.empty()) return;
  const WindowOptions window{mc.rule, mc.form};
  const double mean_r = state.mean_radius();
  const bool truth = !fractures.fractures.empty();
  const std::filesystem::path maps = dir / "maps";
  std::filesystem::create_directories(maps);
  const WindowMeasurer measurer(state, window);
  for (double ratio : mc.map_ratios.empty() ? mc.window_ratios : mc.map_ratios) {
    const WindowLayoutOptions layout = map_layout(mc, ratio, mean_r);
    const StageMeasurement m =
        measure_stage(measurer, sample, layout, {truth ? &fractures : nullptr});
    const std::string stem = fmt::format("coordination_rw{:.2f}", ratio);
    write_map_csv(maps / (stem + ".csv"), m.map, truth ? &m.mauldon : nullptr);
    write_map_png(maps / (stem + ".png"), m.map, truth ? &fractures : nullptr,
                  fmt::format("stage '{}': coordination number, R_w/2R = {:.2f}", name, ratio));
    if (layout.kind == LayoutKind::square) write_map_vti(maps / (stem + ".vti"), m.map);
  }
  if (!mc.invert || !truth) return;
  const SweepResult sweep = run_window_sweep(state, sample, fractures, sweep_options(mc, mean_r));
  write_sweep_csv(dir / "window_sweep.csv", sweep);
  write_sweep_draws_csv(dir / "window_sweep_draws.csv", sweep);
  write_sweep_png(dir / "window_sweep.png", sweep,
                  fmt::format("stage '{}': crack length error", name));
  write_json(dir / "window_sweep.json", sweep_json(sweep));
}

}  // namespace demdfn
