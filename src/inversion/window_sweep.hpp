// Window sweep (SPEC section 6): one model state measured with a list of window sizes
// R_w/2R (default 0.5, 0.6, ..., 1.6; R the mean particle radius), on K grid phases each
// (window_layout.hpp), each map binarised, its cracks extracted and matched to the true DFN
// (each grid is one measure_stage(): stage_measurement.hpp).
// The error of a window size is the distribution of the DFN relative length errors of its K
// maps (error_statistics.hpp): the error curve is their mean, with its spread; the optimal
// window follows both criteria of optimal_window.hpp on the mean curve, with a bootstrap
// interval over the draws. With K = 1 the one map is the centred grid of earlier versions.
// Its files (a CSV with one row per size, a CSV of every draw, a PNG of the curve with its band
// and the chosen points, JSON): output/sweep_outputs.hpp.
#pragma once
#include <string>
#include <vector>

#include "inversion/error_statistics.hpp"
#include "inversion/map_inversion.hpp"
#include "inversion/optimal_window.hpp"
#include "inversion/stage_measurement.hpp"
#include "measure/window_layout.hpp"

namespace demdfn {

std::vector<double> default_window_ratios();  // 0.5, 0.6, ..., 1.6

struct SweepOptions {
  std::vector<double> ratios = default_window_ratios();
  double spacing_factor = kDefaultSpacingFactor;  // spacing = factor * R_w
  double margin = 0.0;                            // layout margin, m
  LayoutKind layout = LayoutKind::square;
  std::size_t phases = 1;  // K grid phases per window size (grid_phases)
  WindowOptions window;
  InversionOptions inversion;
  double tolerance = kDefaultWindowTolerance;
  BootstrapOptions bootstrap;
};

// One map of a window size: its grid phase, what was found and its DFN error.
struct SweepDraw {
  Vec2 phase;
  std::size_t windows = 0, cracked = 0, cracks = 0, merged = 0, missed = 0, false_positives = 0;
  std::size_t member_visits = 0;  // sum of the windows' members: the cost of measuring the map
  double estimated_length = 0.0;  // m, components linked to a fracture
  double error = 0.0;             // DFN relative length error
};

struct SweepPoint {
  double ratio = 0.0, radius = 0.0;
  std::size_t windows = 0, cracked = 0;  // of the first phase's map
  MapInversion inversion;                // of the first phase's map (the centred grid)
  std::vector<SweepDraw> draws;          // one per grid phase
  ErrorStatistics statistics;            // of the draws' errors
  double error = 0.0;                    // their mean: the error curve
  // Cost of one map, means over the phases: windows, member visits, and CPU seconds of
  // measuring and inverting it.
  double mean_windows = 0.0, mean_member_visits = 0.0, map_cpu_seconds = 0.0;
  // Mauldon estimators of the true DFN pooled over the first phase's windows inside the sample
  // (the same circles): n and m summed, mean trace length (pi R_w / 2) (sum m / sum n) (NaN
  // when sum n = 0), P21 = sum m / (4 R_w windows), P20 = sum n / (2 pi R_w^2 windows).
  std::size_t mauldon_windows = 0, mauldon_n = 0, mauldon_m = 0;
  double mauldon_mean_length = 0.0, mauldon_p21 = 0.0, mauldon_p20 = 0.0;
};

struct SweepResult {
  std::vector<SweepPoint> points;
  OptimalWindow optimal;         // both criteria on the mean curve
  OptimumWithInterval interval;  // the same with bootstrap intervals
  double mean_radius = 0.0;
  SweepOptions options;  // what the sweep ran with
  std::vector<double> ratios() const;
  std::vector<double> errors() const;              // the mean curve
  std::vector<std::vector<double>> draws() const;  // per window size, every draw's error
};

SweepResult run_window_sweep(const StateView& model, const Domain& sample, const FractureSet& truth,
                             const SweepOptions& options = {});

}  // namespace demdfn
