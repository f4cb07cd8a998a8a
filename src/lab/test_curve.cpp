#include "lab/test_curve.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace demdfn {

double fitted_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0.0;
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < n; ++k) mx += x[k], my += y[k];
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  return sxx > 0.0 ? sxy / sxx : 0.0;
}

bool poisson_ratio_valid(double nu) {
  return std::isfinite(nu) && nu > -1.0 && nu < 0.5;
}

CurveResults analyse_curve(const std::vector<CurveRow>& rows, double fit_from, double fit_to) {
  CurveResults r;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (!r.has_peak || rows[k].axial_stress > r.peak_stress) {
      r.has_peak = true;
      r.peak_stress = rows[k].axial_stress;
      r.peak_row = k;
    }
  if (!r.has_peak || !(r.peak_stress > 0.0)) {
    r.has_peak = false;
    return r;
  }
  for (std::size_t k = r.peak_row + 1; k < rows.size() && !r.peak_reached; ++k)
    r.peak_reached = rows[k].axial_stress <= (1.0 - kPeakDrop) * r.peak_stress;
  r.strain_at_peak = rows[r.peak_row].axial_strain;
  r.peak_step = rows[r.peak_row].step;
  std::vector<double> gauge, platen, stress, gauge_stress, lateral;
  std::size_t fit_first = rows.size(), fit_last = rows.size();
  double peak_force = 0.0;
  for (std::size_t k = 0; k <= r.peak_row; ++k)
    peak_force = std::max(peak_force, 0.5 * (rows[k].force_top + rows[k].force_bottom));
  for (std::size_t k = 0; k <= r.peak_row; ++k) {
    const CurveRow& row = rows[k];
    const double mean_force = 0.5 * (row.force_top + row.force_bottom);
    if (mean_force > 0.1 * peak_force)
      r.max_force_mismatch =
          std::max(r.max_force_mismatch, std::abs(row.force_top - row.force_bottom) / mean_force);
    if (row.axial_stress < fit_from * r.peak_stress || row.axial_stress > fit_to * r.peak_stress)
      continue;
    if (stress.empty()) fit_first = k;
    fit_last = k;
    gauge.push_back(row.gauge_axial_strain);
    platen.push_back(row.axial_strain);
    stress.push_back(row.axial_stress);
    gauge_stress.push_back(row.gauge_axial_stress);
    lateral.push_back(row.gauge_lateral_strain);
  }
  r.fit_points = stress.size();
  r.youngs_modulus = fitted_slope(gauge, gauge_stress);
  r.youngs_modulus_platens = fitted_slope(platen, stress);
  r.poisson_ratio = -fitted_slope(gauge, lateral);
  r.poisson_valid = poisson_ratio_valid(r.poisson_ratio);
  if (!r.poisson_valid) {
    const std::uint64_t breaks_at_start =
        fit_first < rows.size() ? rows[fit_first].broken_tension + rows[fit_first].broken_shear : 0;
    const std::uint64_t breaks_at_end =
        fit_last < rows.size() ? rows[fit_last].broken_tension + rows[fit_last].broken_shear : 0;
    if (r.fit_points < 3)
      r.poisson_note = fmt::format("{} row(s) in the fit range: too few for a slope", r.fit_points);
    else if (breaks_at_end > breaks_at_start)
      r.poisson_note =
          fmt::format("{} bond(s) broke within the fit range: the lateral strain is not elastic",
                      breaks_at_end - breaks_at_start);
    else
      r.poisson_note =
          "no bond broke within the fit range, but the gauge region's lateral strain is not an "
          "elastic response of the lattice (fractures opening or sliding in the gauge region)";
    r.poisson_note =
        fmt::format("nu = {:.3g} outside (-1, 0.5): {}", r.poisson_ratio, r.poisson_note);
  }
  return r;
}

double brazilian_tensile_strength(double force, double diameter, double thickness) {
  return 2.0 * force / (std::numbers::pi * diameter * thickness);
}

}  // namespace demdfn
