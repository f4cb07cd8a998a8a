// The stress-strain record of a laboratory test and what is derived from it: peak, Young's
// modulus and Poisson's ratio by least squares over a documented range, the quasi-static
// check, and the Brazilian tensile strength. Pure functions on the rows: testable alone.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace demdfn {

struct CurveRow {
  std::uint64_t step = 0;
  double time = 0.0;
  double axial_strain = 0.0;  // from the platen (or grip) displacement, loading sense positive
  double gauge_axial_strain = 0.0;    // least-squares strain of the central gauge region
  double gauge_lateral_strain = 0.0;  // same, lateral (extension positive)
  double axial_stress = 0.0;          // Pa, loading sense positive (compression test: compressive)
  // Average axial stress of the gauge region (Love formula over its disks' bonds and
  // contacts, measurement-circle style), loading sense positive.
  double gauge_axial_stress = 0.0;
  double force_top = 0.0;     // N, magnitude of the axial force on the top platen / grip
  double force_bottom = 0.0;  // N, same for the bottom one
  std::uint64_t broken_tension = 0;
  std::uint64_t broken_shear = 0;
};

struct CurveResults {
  bool has_peak = false;  // some row carries a positive stress
  // The highest stress was followed by a fall of at least kPeakDrop of it before the record
  // ended: a strength. Otherwise the test stopped while the stress was still rising (or
  // level) and the highest stress is no peak.
  bool peak_reached = false;
  double peak_stress = 0.0;     // Pa
  double strain_at_peak = 0.0;  // platen strain
  std::uint64_t peak_step = 0;
  std::size_t peak_row = 0;
  double youngs_modulus = 0.0;          // Pa, gauge stress vs gauge axial strain over the fit range
  double youngs_modulus_platens = 0.0;  // Pa, platen stress vs platen strain, same range
  double poisson_ratio = 0.0;           // -d(lateral)/d(axial) over the fit range, gauge strains
  // A Poisson ratio outside (-1, 0.5) is no elastic constant of this material (the lattice's
  // own is at most 1/3): flagged invalid, with the cause found in the record.
  bool poisson_valid = false;
  std::string poisson_note;  // why it is invalid (empty when valid)
  std::size_t fit_points = 0;
  double max_force_mismatch = 0.0;  // before the peak, where the force exceeds 10 % of its peak
};

inline constexpr double kPeakDrop = 0.05;

// Whether a Poisson ratio lies in (-1, 0.5).
bool poisson_ratio_valid(double nu);

// Least-squares slope of y(x); 0 when fewer than two distinct x.
double fitted_slope(const std::vector<double>& x, const std::vector<double>& y);

// Peak, moduli over [fit_from, fit_to] x peak stress (pre-peak rows only) and the largest
// relative platen force mismatch |F_top - F_bottom| / mean(F_top, F_bottom) before the peak.
CurveResults analyse_curve(const std::vector<CurveRow>& rows, double fit_from, double fit_to);

// Brazilian tensile strength sigma_t = 2 F / (pi D t).
double brazilian_tensile_strength(double force, double diameter, double thickness);

}  // namespace demdfn
