// Window sweep: maps at several window sizes, their inversion, the error curve and the
// optimal window (the files: output/sweep_outputs.cpp).
#include "inversion/window_sweep.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"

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

SweepResult run_window_sweep(const StateView& model, const Domain& sample, const FractureSet& truth,
                             const SweepOptions& options) {
  if (options.ratios.empty()) throw Error("window sweep: no window sizes given");
  SweepResult s;
  s.mean_radius = model.mean_radius();
  const WindowMeasurer measurer(model, options.window);
  for (double ratio : options.ratios) {
    SweepPoint p;
    p.ratio = ratio;
    p.radius = window_radius_from_ratio(ratio, s.mean_radius);
    StageMeasurement m = measure_stage(
        measurer, sample, {p.radius, options.spacing_factor * p.radius, options.margin}, &truth,
        &options.inversion);
    p.inversion = std::move(*m.inversion);
    p.windows = m.map.layout.size();
    p.cracked = p.inversion.binary.cracked_count;
    p.error = p.inversion.result.dfn_error;
    for (const MauldonEstimate& e : m.mauldon) {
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
    s.points.push_back(std::move(p));
  }
  s.optimal = select_optimal_window(s.ratios(), s.errors(), options.tolerance);
  return s;
}

}  // namespace demdfn
