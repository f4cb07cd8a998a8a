// Window sweep: maps at several window sizes, their inversion, the error curve and the
// optimal window (the files: output/sweep_outputs.cpp).
#include "inversion/window_sweep.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/cpu_time.hpp"
#include "core/error.hpp"
#include "inversion/sweep_rules.hpp"

namespace demdfn {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> default_window_ratios() {
  std::vector<double> r;
  for (int k = 5; k <= 16; ++k) r.push_back(k / 10.0);
  return r;
}

std::vector<double> SweepResult::ratios() const {
  std::vector<double> v;
  for (const SweepPoint& p : points) v.push_back(p.ratio);
  return v;
}

std::vector<double> SweepResult::errors() const {
  std::vector<double> v;
  for (const SweepPoint& p : points) v.push_back(p.error);
  return v;
}

std::vector<std::vector<double>> SweepResult::draws() const {
  std::vector<std::vector<double>> v;
  for (const SweepPoint& p : points) {
    v.emplace_back();
    for (const SweepDraw& d : p.draws) v.back().push_back(d.error);
  }
  return v;
}

namespace {

SweepDraw draw_of(const CoordinationMap& map, const MapInversion& inv, Vec2 phase) {
  SweepDraw d;
  d.phase = phase;
  d.windows = map.windows.size();
  for (const WindowMeasurement& w : map.windows) d.member_visits += w.members();
  const InversionResult& r = inv.result;
  d.cracked = inv.binary.cracked_count;
  d.cracks = r.cracks.size();
  d.merged = r.merged_ids.size();
  d.missed = r.missed_ids.size();
  d.false_positives = r.false_positives.size();
  d.estimated_length = r.estimated_total_length;
  d.error = r.dfn_error;
  return d;
}

void add_mauldon(SweepPoint& p, const std::vector<MauldonEstimate>& windows) {
  for (const MauldonEstimate& e : windows) {
    if (!std::isfinite(e.p21)) continue;
    ++p.mauldon_windows;
    p.mauldon_n += e.ends_inside;
    p.mauldon_m += e.intersections;
  }
  const double nw = static_cast<double>(p.mauldon_windows);
  p.mauldon_mean_length = p.mauldon_n ? 0.5 * std::numbers::pi * p.radius *
                                            static_cast<double>(p.mauldon_m) /
                                            static_cast<double>(p.mauldon_n)
                                      : kNaN;
  p.mauldon_p21 = nw > 0 ? static_cast<double>(p.mauldon_m) / (4.0 * p.radius * nw) : kNaN;
  p.mauldon_p20 = nw > 0 ? static_cast<double>(p.mauldon_n) /
                               (2.0 * std::numbers::pi * p.radius * p.radius * nw)
                         : kNaN;
}

}  // namespace

SweepResult run_window_sweep(const StateView& model, const Domain& sample, const FractureSet& truth,
                             const SweepOptions& options) {
  if (options.ratios.empty()) throw Error("window sweep: no window sizes given");
  if (options.phases == 0) throw Error("window sweep: at least one grid phase is needed");
  if (const std::string order = window_ratio_order(options.ratios); !order.empty())
    throw Error("window sweep: " + order);
  SweepResult s;
  s.options = options;
  s.mean_radius = model.mean_radius();
  const WindowMeasurer measurer(model, options.window);
  InversionOptions inversion = options.inversion;
  if (!(inversion.particle_radius > 0.0)) inversion.particle_radius = s.mean_radius;
  const std::vector<Vec2> phases = grid_phases(options.phases);
  for (double ratio : options.ratios) {
    SweepPoint p;
    p.ratio = ratio;
    p.radius = window_radius_from_ratio(ratio, s.mean_radius);
    const double cpu0 = thread_cpu_seconds();
    for (std::size_t k = 0; k < phases.size(); ++k) {
      WindowLayoutOptions lo{p.radius, options.spacing_factor * p.radius, options.margin};
      lo.kind = options.layout;
      lo.phase = phases[k];
      // The Mauldon estimators of the true DFN are pooled over the first phase's windows.
      StageMeasurement m =
          measure_stage(measurer, sample, lo, {&truth, &inversion, MapContent::values, k == 0});
      p.draws.push_back(draw_of(m.map, *m.inversion, phases[k]));
      if (k == 0) {
        p.windows = m.map.layout.size();
        p.cracked = m.inversion->binary.cracked_count;
        p.inversion = std::move(*m.inversion);
        add_mauldon(p, m.mauldon);
      }
    }
    const double maps = static_cast<double>(phases.size());
    p.map_cpu_seconds = (thread_cpu_seconds() - cpu0) / maps;
    std::vector<double> errors;
    for (const SweepDraw& d : p.draws) {
      errors.push_back(d.error);
      p.mean_windows += static_cast<double>(d.windows) / maps;
      p.mean_member_visits += static_cast<double>(d.member_visits) / maps;
    }
    p.statistics = error_statistics(errors);
    p.error = p.statistics.count ? p.statistics.mean : kNaN;
    s.points.push_back(std::move(p));
  }
  s.interval = optimum_with_interval(s.ratios(), s.draws(), options.tolerance, options.bootstrap);
  s.optimal = s.interval.mean_curve;
  return s;
}

}  // namespace demdfn
