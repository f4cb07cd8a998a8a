// How many grid phases a window sweep needs: the crack models of a study run with
// --keep-states are swept again at K = 1, 2, 4, ... grid phases and compared with a reference
// of many phases (docs/coordination.md, "Grid phases"). Also times the sweep as earlier
// versions measured it (one centred grid, every window measured in full, extent estimator)
// against the default (K phases, values only, deficit-profile estimator), alternated model by
// model in this one process, CPU time of this thread.
//
//   demdfn_grid_phases STUDY_DIR OUT.csv [K_REF [K ...]]
//
// The earlier sweep's Mauldon estimates built the traces' index once per window; that is kept
// here, so that the ratio compares with what earlier versions cost.
//
// Writes one row per K: models, median and 90th percentile over the models of the largest
// difference between the model's mean error curve and the reference's, the share of models
// whose tolerance optimum is the reference's, the median width of the optimum's bootstrap
// interval, and the CPU seconds per sweep; and prints the paired timing.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/cpu_time.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/mauldon.hpp"
#include "inversion/window_sweep.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "output/measure_params.hpp"
#include "solver/model.hpp"

namespace fs = std::filesystem;
using namespace demdfn;

namespace {

struct Case {
  std::string name;
  Model model;
  FractureSet truth;
  Domain sample;
};

std::vector<Case> load_cases(const fs::path& study) {
  std::vector<Case> cases;
  std::vector<fs::path> folders;
  for (const auto& e : fs::recursive_directory_iterator(study))
    if (e.is_regular_file() && e.path().filename() == "state.bin" &&
        e.path().parent_path().filename() == "initial")
      folders.push_back(e.path().parent_path().parent_path().parent_path());
  std::sort(folders.begin(), folders.end());
  for (const fs::path& f : folders) {
    if (!fs::exists(f / "fractures.csv")) continue;
    const std::string name = f.filename().string();
    if (name.rfind("case", 0) == 0) continue;  // crack studies only
    Case c;
    c.name = name;
    const auto bytes = read_checkpoint((f / "stages" / "initial" / "state.bin").string(), 0);
    BinaryReader reader(bytes.data(), bytes.size());
    c.model.load(reader);
    c.truth = read_fractures((f / "fractures.csv").string());
    c.sample = model_extent(c.model);
    cases.push_back(std::move(c));
  }
  return cases;
}

SweepOptions options_for(const Case& c, std::size_t phases) {
  SweepOptions o;
  o.margin = 2.0 * c.model.mean_radius();
  o.phases = phases;
  o.inversion.length = LengthEstimator::deficit_profile;
  return o;
}

// The sweep of earlier versions: the centred grid, every window measured in full (porosity and
// stress too), the extent estimator.
double legacy_sweep_seconds(const Case& c) {
  const double t0 = thread_cpu_seconds();
  const WindowMeasurer measurer(c.model);
  const double mean_r = c.model.mean_radius();
  InversionOptions io;
  io.length = LengthEstimator::centres_plus_spacing;
  double sink = 0.0;
  for (double ratio : default_window_ratios()) {
    const double rw = window_radius_from_ratio(ratio, mean_r);
    const WindowLayout layout = grid_layout(c.sample, {rw, 2.0 * rw, 2.0 * mean_r});
    const CoordinationMap map = measure_map(measurer, layout, MapContent::full);
    sink += invert_map(map, c.truth, io).result.dfn_error;
    // Earlier versions estimated each window on its own (one trace index per window).
    for (std::size_t k = 0; k < layout.size(); ++k) {
      const MauldonCircle circle{layout.centre(k), layout.radius};
      if (c.sample.contains_disc(circle.centre, circle.radius))
        sink += mauldon_estimate(c.truth, circle, c.sample).p21;
    }
  }
  const double t = thread_cpu_seconds() - t0;
  return std::isfinite(sink) ? t : t + 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    fmt::print(stderr, "usage: demdfn_grid_phases STUDY_DIR OUT.csv [K_REF [K ...]]\n");
    return 2;
  }
  const std::vector<Case> cases = load_cases(argv[1]);
  if (cases.empty()) {
    fmt::print(stderr,
               "{}: no crack model with stages/initial/state.bin (run the study with "
               "--keep-states)\n",
               argv[1]);
    return 1;
  }
  const std::size_t reference = argc > 3 ? std::stoul(argv[3]) : 128;
  std::vector<std::size_t> ks;
  for (int a = 4; a < argc; ++a) ks.push_back(std::stoul(argv[a]));
  if (ks.empty()) ks = {1, 2, 4, 8, 12, 16, 24, 32, 64};

  std::vector<SweepResult> ref;
  for (const Case& c : cases)
    ref.push_back(run_window_sweep(c.model, c.sample, c.truth, options_for(c, reference)));

  CsvWriter csv(argv[2], {"phases", "models", "curve_difference_median", "curve_difference_p90",
                          "same_optimum_share", "interval_width_median", "cpu_seconds_per_sweep"});
  for (std::size_t k : ks) {
    std::vector<double> diff, width;
    std::size_t same = 0;
    double cpu = 0.0;
    for (std::size_t m = 0; m < cases.size(); ++m) {
      const double t0 = thread_cpu_seconds();
      const SweepResult s = run_window_sweep(cases[m].model, cases[m].sample, cases[m].truth,
                                             options_for(cases[m], k));
      cpu += thread_cpu_seconds() - t0;
      double worst = 0.0;
      for (std::size_t r = 0; r < s.points.size(); ++r)
        if (std::isfinite(s.points[r].error) && std::isfinite(ref[m].points[r].error))
          worst = std::max(worst, std::abs(s.points[r].error - ref[m].points[r].error));
      diff.push_back(worst);
      same += s.optimal.tolerance_index == ref[m].optimal.tolerance_index;
      width.push_back(s.interval.tolerance.hi - s.interval.tolerance.lo);
    }
    csv.row(k, cases.size(), quantile(diff, 0.5), quantile(diff, 0.9),
            static_cast<double>(same) / static_cast<double>(cases.size()), quantile(width, 0.5),
            cpu / static_cast<double>(cases.size()));
    fmt::print(
        "K = {:3}: curve difference median {:.4f}, 90 % {:.4f}; same optimum {}/{}; "
        "interval width median {:.2f}; {:.3f} s per sweep\n",
        k, quantile(diff, 0.5), quantile(diff, 0.9), same, cases.size(), quantile(width, 0.5),
        cpu / static_cast<double>(cases.size()));
  }
  csv.close();

  // Paired timing, alternated model by model.
  const std::size_t k_default = MeasureParams{}.grid_phases;
  double legacy = 0.0, current = 0.0;
  for (const Case& c : cases) {
    legacy += legacy_sweep_seconds(c);
    const double t0 = thread_cpu_seconds();
    run_window_sweep(c.model, c.sample, c.truth, options_for(c, k_default));
    current += thread_cpu_seconds() - t0;
  }
  fmt::print(
      "sweep CPU over {} models: earlier sweep (1 grid, full windows, extent) {:.2f} s; "
      "default (K = {}, values, deficit profile) {:.2f} s; ratio {:.2f}\n",
      cases.size(), legacy, k_default, current, current / legacy);
  return 0;
}
