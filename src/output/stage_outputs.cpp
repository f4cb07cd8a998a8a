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
  const LayoutKind layout_kind =
      mc.layout == MeasureParams::Layout::hexagonal ? LayoutKind::hexagonal : LayoutKind::square;
  const WindowMeasurer measurer(state, window);
  for (double ratio : mc.map_ratios.empty() ? mc.window_ratios : mc.map_ratios) {
    WindowLayoutOptions layout;
    layout.radius = window_radius_from_ratio(ratio, mean_r);
    layout.spacing = mc.spacing_factor * layout.radius;
    layout.margin = mc.margin * 2.0 * mean_r;
    layout.kind = layout_kind;
    const StageMeasurement m =
        measure_stage(measurer, sample, layout, {truth ? &fractures : nullptr});
    const std::string stem = fmt::format("coordination_rw{:.2f}", ratio);
    write_map_csv(maps / (stem + ".csv"), m.map, truth ? &m.mauldon : nullptr);
    write_map_png(maps / (stem + ".png"), m.map, truth ? &fractures : nullptr,
                  fmt::format("stage '{}': coordination number, R_w/2R = {:.2f}", name, ratio));
    if (layout_kind == LayoutKind::square) write_map_vti(maps / (stem + ".vti"), m.map);
  }
  if (!mc.invert || !truth) return;
  SweepOptions sweep_options;
  sweep_options.ratios = mc.window_ratios;
  sweep_options.spacing_factor = mc.spacing_factor;
  sweep_options.margin = mc.margin * 2.0 * mean_r;
  sweep_options.window = window;
  sweep_options.tolerance = mc.tolerance;
  sweep_options.inversion.skeleton = mc.extraction == MeasureParams::Extraction::skeleton;
  sweep_options.phases = mc.grid_phases;
  sweep_options.layout = layout_kind;
  using Estimator = MeasureParams::LengthEstimator;
  sweep_options.inversion.length =
      mc.length_estimator == Estimator::deficit_profile ? LengthEstimator::deficit_profile
      : mc.length_estimator == Estimator::centres       ? LengthEstimator::centres
                                                        : LengthEstimator::centres_plus_spacing;
  const SweepResult sweep = run_window_sweep(state, sample, fractures, sweep_options);
  write_sweep_csv(dir / "window_sweep.csv", sweep);
  write_sweep_draws_csv(dir / "window_sweep_draws.csv", sweep);
  write_sweep_png(dir / "window_sweep.png", sweep,
                  fmt::format("stage '{}': crack length error", name));
  write_json(dir / "window_sweep.json", sweep_json(sweep));
}

}  // namespace demdfn
