#include "lab/test_curve.hpp"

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
  r.strain_at_peak = rows[r.peak_row].axial_strain;
  r.peak_step = rows[r.peak_row].step;
  std::vector<double> gauge, platen, stress, gauge_stress, lateral;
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
  return r;
}

double brazilian_tensile_strength(double force, double diameter, double thickness) {
  return 2.0 * force / (std::numbers::pi * diameter * thickness);
}

}  // namespace demdfn
