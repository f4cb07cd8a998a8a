// Window sweep (SPEC section 6): one model state measured with a list of window sizes
// R_w/2R (default 0.5, 0.6, ..., 1.6; R the mean particle radius), each map binarised,
// its cracks extracted and matched to the true DFN. The error curve is the DFN relative
// length error per window size; each size is one measure_stage() (stage_measurement.hpp).
// The optimal window follows both criteria of
// optimal_window.hpp. Its files (a CSV with one row per size, a PNG of the curve with the
// chosen points, JSON): output/sweep_outputs.hpp.
#pragma once
#include <string>
#include <vector>

#include "inversion/map_inversion.hpp"
#include "inversion/optimal_window.hpp"
#include "inversion/stage_measurement.hpp"

namespace demdfn {

std::vector<double> default_window_ratios();  // 0.5, 0.6, ..., 1.6

struct SweepOptions {
  std::vector<double> ratios = default_window_ratios();
  double spacing_factor = 2.0;  // spacing = factor * R_w
  double margin = 0.0;          // layout margin, m
  WindowOptions window;
  InversionOptions inversion;
  double tolerance = 0.05;
};

struct SweepPoint {
  double ratio = 0.0, radius = 0.0;
  std::size_t windows = 0, cracked = 0;
  MapInversion inversion;
  double error = 0.0;  // DFN relative length error
  // Mauldon estimators of the true DFN pooled over the windows inside the sample (the same
  // circles): n and m summed, mean trace length (pi R_w / 2) (sum m / sum n) (NaN when
  // sum n = 0), P21 = sum m / (4 R_w windows), P20 = sum n / (2 pi R_w^2 windows).
  std::size_t mauldon_windows = 0, mauldon_n = 0, mauldon_m = 0;
  double mauldon_mean_length = 0.0, mauldon_p21 = 0.0, mauldon_p20 = 0.0;
};

struct SweepResult {
  std::vector<SweepPoint> points;
  OptimalWindow optimal;
  double mean_radius = 0.0;
  std::vector<double> ratios() const;
  std::vector<double> errors() const;
};

SweepResult run_window_sweep(const StateView& model, const Domain& sample, const FractureSet& truth,
                             const SweepOptions& options = {});

}  // namespace demdfn
