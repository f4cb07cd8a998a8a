// `demdfn measure` and `demdfn invert`: coordination maps and crack inversion of a saved
// model state (a stage's state.bin or a run's checkpoint.bin, or a folder holding one).
// The callbacks only parse options and call the library; every bad value throws
// demdfn::Error (printed by main, exit code 1).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "inversion/stage_measurement.hpp"
#include "inversion/sweep_rules.hpp"
#include "inversion/window_sweep.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint.hpp"
#include "io/durable_file.hpp"
#include "measure/coordination_map.hpp"
#include "option_rules.hpp"
#include "output/map_outputs.hpp"
#include "output/measure_params.hpp"
#include "output/model_summary.hpp"
#include "output/sweep_outputs.hpp"
#include "solver/model.hpp"

namespace demdfn::cli {
namespace {

namespace fs = std::filesystem;

Model load_state(const std::string& where) {
  fs::path path = where;
  if (fs::is_directory(path)) {
    if (fs::exists(path / "state.bin"))
      path /= "state.bin";
    else if (fs::exists(path / "checkpoint.bin"))
      path /= "checkpoint.bin";
    else
      throw Error(fmt::format("{}: no state.bin or checkpoint.bin in the folder", where));
  }
  const std::vector<unsigned char> bytes = read_checkpoint(path.string(), 0);
  BinaryReader reader(bytes.data(), bytes.size());
  Model m;
  m.load(reader);
  return m;
}

// The defaults of the options are a run's [measure] defaults (output/measure_params.hpp).
const MeasureParams kMeasureDefaults{};

struct CommonArgs {
  std::string state, out, fractures;
  std::string rule = to_string(kMeasureDefaults.rule);
  std::string form = to_string(kMeasureDefaults.form);
  std::string layout{name_of(kMeasureDefaults.layout)};
  std::string estimator{name_of(kMeasureDefaults.length_estimator)};
  std::vector<double> sample;
  double margin_ratio = kMeasureDefaults.margin;  // layout margin in particle diameters
  bool skeleton = false;  // --skeleton: skeleton extraction instead of components
};

// "a, b or c" of a list of names, the first marked as the default.
std::string names_with_default(const std::vector<std::string>& names, std::string_view chosen) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    out += k == 0 ? "" : k + 1 == names.size() ? " or " : ", ";
    out += names[k];
    if (names[k] == chosen) out += " (default)";
  }
  return out;
}

void add_common(CLI::App* c, CommonArgs& a) {
  c->add_option("STATE", a.state, "state.bin / checkpoint.bin, or a stage or run folder")
      ->required();
  c->add_option("--out", a.out, "output folder (created)")->required();
  c->add_option("--rule", a.rule,
                "counting rule: " + names_with_default(count_rule_names(), a.rule));
  c->add_option("--form", a.form,
                fmt::format("coordination form: {} (sum M / N) or {} (default {})",
                            to_string(CoordinationForm::itasca),
                            to_string(CoordinationForm::thornton), a.form));
  c->add_option("--sample", a.sample, "sample rectangle x0 y0 x1 y1 (m); default: disk extent")
      ->expected(4)
      ->check(finite("m"));
  c->add_option("--margin", a.margin_ratio,
                fmt::format("windows closer than this many particle diameters to the boundary "
                            "are cut (default {})",
                            a.margin_ratio))
      ->check(non_negative("particle diameters"));
  add_memory_limit_option(c);
  c->add_option("--fractures", a.fractures, "true DFN (any format dfn import reads)");
  c->add_flag("--skeleton", a.skeleton, "extract cracks from the skeleton (crossed cracks)");
  c->add_option("--layout", a.layout,
                "window centres: " + names_with_default({to_string(LayoutKind::square),
                                                         to_string(LayoutKind::hexagonal)},
                                                        a.layout));
  c->add_option("--estimator", a.estimator,
                fmt::format("crack length: {} (ends from the deficit profile along each crack), "
                            "{} (cells' extent plus one spacing) or {} (default {})",
                            name_of(MeasureParams::LengthEstimator::deficit_profile),
                            name_of(MeasureParams::LengthEstimator::extent),
                            name_of(MeasureParams::LengthEstimator::centres), a.estimator));
}

LayoutKind layout_of(const CommonArgs& a) {
  const auto k = layout_kind_from_name(a.layout);
  if (!k) throw Error(fmt::format("--layout: '{}' is neither square nor hexagonal", a.layout));
  return *k;
}

InversionOptions inversion_options(const CommonArgs& a, const Model& m) {
  InversionOptions io;
  io.skeleton = a.skeleton;
  const auto e = length_estimator_from_name(a.estimator);
  if (!e)
    throw Error(
        fmt::format("--estimator: unknown estimator '{}'; expected deficit-profile, "
                    "extent or centres",
                    a.estimator));
  io.length = *e;
  io.particle_radius = m.mean_radius();
  return io;
}

WindowOptions window_options(const CommonArgs& a) {
  WindowOptions w;
  const auto rule = count_rule_from_name(a.rule);
  if (!rule) throw Error(fmt::format("--rule: unknown rule '{}'", a.rule));
  w.rule = *rule;
  const auto form = coordination_form_from_name(a.form);
  if (!form) throw Error(fmt::format("--form: '{}' is neither itasca nor thornton", a.form));
  w.form = *form;
  return w;
}

Domain sample_of(const CommonArgs& a, const Model& m) {
  if (a.sample.empty()) return model_extent(m);
  return Domain::rectangle(a.sample[0], a.sample[1], a.sample[2], a.sample[3]);
}

// A window larger than the sample measures nothing: refused naming the option and its value.
void require_window_fits(std::string_view option, double value, double rw, const Domain& sample) {
  const Box box = sample.bounds();
  const double longer = std::max(box.width(), box.height());
  if (2.0 * rw <= longer) return;
  throw Error(
      fmt::format("{}: {} gives windows of radius R_w = {:.4g} m, too large for the "
                  "{:.4g} x {:.4g} m sample: expected 2 R_w <= {:.4g} m",
                  option, value, rw, box.width(), box.height(), longer));
}

nlohmann::json tally_json(const CoordinationTally& t) {
  auto opt = [](std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  return {{"particles", t.particles},     {"contact_sum", t.contact_sum},
          {"one_contact", t.one_contact}, {"no_contact", t.no_contact},
          {"itasca", opt(t.itasca())},    {"thornton", opt(t.thornton())}};
}

struct MeasureArgs : CommonArgs {
  std::optional<double> window, ratio, spacing;
  std::vector<double> phase;
};

void run_measure(const MeasureArgs& a) {
  if (a.window.has_value() == a.ratio.has_value())
    throw Error("give exactly one of --window and --window-ratio");
  make_output_folder(a.out);
  const Model m = load_state(a.state);
  const WindowOptions w = window_options(a);
  const double mean_r = m.mean_radius();
  const double rw = a.window ? *a.window : window_radius_from_ratio(*a.ratio, mean_r);
  const Domain sample = sample_of(a, m);
  require_window_fits(a.window ? "--window" : "--window-ratio", a.window ? *a.window : *a.ratio, rw,
                      sample);
  std::optional<FractureSet> truth;
  if (!a.fractures.empty()) truth = read_fractures(a.fractures);
  WindowLayoutOptions lo{rw, a.spacing.value_or(0.0), a.margin_ratio * 2.0 * mean_r};  // 0: default
  lo.kind = layout_of(a);
  if (a.phase.size() == 2) lo.phase = {a.phase[0], a.phase[1]};
  const InversionOptions io = inversion_options(a, m);
  const WindowMeasurer measurer(m, w);
  const StageMeasurement stage =
      measure_stage(measurer, sample, lo, {truth ? &*truth : nullptr, &io});
  const CoordinationMap& map = stage.map;
  const WindowLayout& layout = map.layout;
  const fs::path out = a.out;
  write_map_csv(out / "coordination_map.csv", map, truth ? &stage.mauldon : nullptr);
  write_map_png(out / "coordination_map.png", map, truth ? &*truth : nullptr);
  if (layout.kind == LayoutKind::square) write_map_vti(out / "coordination_map.vti", map);
  nlohmann::json j{{"rule", to_string(w.rule)},
                   {"form", to_string(w.form)},
                   {"mean_radius_m", mean_r},
                   {"window_radius_m", rw},
                   {"window_ratio", rw / (2.0 * mean_r)},
                   {"spacing_m", layout.spacing},
                   {"layout", to_string(layout.kind)},
                   {"phase", {layout.phase.x, layout.phase.y}},
                   {"nx", layout.nx},
                   {"ny", layout.ny},
                   {"global", tally_json(global_coordination(m, w.rule))}};
  if (stage.inversion) {
    const MapInversion& inv = *stage.inversion;
    j["inversion"] = inversion_json(inv.result);
    j["inversion"]["matrix_value"] = inv.binary.matrix_value;
    j["inversion"]["threshold"] = inv.binary.threshold;
  }
  write_json(out / "coordination.json", j);
  fmt::print("coordination map: {} x {} windows of R_w = {:.4g} m (R_w/2R = {:.3g}) -> {}\n",
             layout.nx, layout.ny, rw, rw / (2.0 * mean_r), a.out);
}

struct InvertArgs : CommonArgs {
  std::vector<double> ratios;
  std::size_t phases = kMeasureDefaults.grid_phases;
  double spacing_factor = kMeasureDefaults.spacing_factor;
  double tolerance = kMeasureDefaults.tolerance;
  std::string threshold = to_string(ThresholdOptions{}.method);
  double threshold_margin = ThresholdOptions{}.margin;
};

void run_invert(const InvertArgs& a) {
  if (a.fractures.empty()) throw Error("invert needs --fractures (the true DFN)");
  if (const std::string order = window_ratio_order(a.ratios); !order.empty())
    throw Error("--ratios: " + order);
  make_output_folder(a.out);
  const Model m = load_state(a.state);
  const FractureSet truth = read_fractures(a.fractures);
  const Domain sample = sample_of(a, m);
  for (double ratio : a.ratios)
    require_window_fits("--ratios", ratio, window_radius_from_ratio(ratio, m.mean_radius()),
                        sample);
  SweepOptions o;
  if (!a.ratios.empty()) o.ratios = a.ratios;
  o.window = window_options(a);
  o.margin = a.margin_ratio * 2.0 * m.mean_radius();
  o.tolerance = a.tolerance;
  o.phases = a.phases;
  o.layout = layout_of(a);
  o.spacing_factor = a.spacing_factor;
  o.inversion = inversion_options(a, m);
  if (a.threshold == to_string(ThresholdMethod::otsu))
    o.inversion.threshold.method = ThresholdMethod::otsu;
  else if (a.threshold != to_string(ThresholdMethod::matrix_margin))
    throw Error(fmt::format("--threshold: '{}' is neither {} nor {}", a.threshold,
                            to_string(ThresholdMethod::matrix_margin),
                            to_string(ThresholdMethod::otsu)));
  o.inversion.threshold.margin = a.threshold_margin;
  const SweepResult s = run_window_sweep(m, sample, truth, o);
  const fs::path out = a.out;
  write_sweep_csv(out / "window_sweep.csv", s);
  write_sweep_draws_csv(out / "window_sweep_draws.csv", s);
  write_sweep_png(out / "window_sweep.png", s);
  write_json(out / "window_sweep.json", sweep_json(s));
  const auto x = s.ratios();
  const OptimumWithInterval& o2 = s.interval;
  fmt::print(
      "optimal R_w/2R over {} grid phase(s): {:.3g}{} (tolerance; interval {:.3g}-{:.3g}), {:.3g} "
      "(knee; interval {:.3g}-{:.3g}) -> {}\n",
      a.phases, x[s.optimal.tolerance_index], o2.censored ? " or larger (every window passed)" : "",
      o2.tolerance.lo, o2.tolerance.hi, x[s.optimal.knee_index], o2.knee.lo, o2.knee.hi, a.out);
}

}  // namespace

void add_measure_commands(CLI::App& app) {
  auto ma = std::make_shared<MeasureArgs>();
  CLI::App* m = app.add_subcommand("measure", "coordination map of a saved model state");
  add_common(m, *ma);
  m->add_option("--window", ma->window, "window radius R_w (m)")->check(positive("m"));
  m->add_option("--window-ratio", ma->ratio, "window size R_w/2R (R: mean particle radius)")
      ->check(positive("R_w/2R"));
  m->add_option("--spacing", ma->spacing,
                fmt::format("window spacing (m); default {} R_w", kDefaultSpacingFactor))
      ->check(positive("m"));
  m->add_option("--phase", ma->phase, "grid phase fx fy in [0, 1): shift of the grid in spacings")
      ->expected(2)
      ->check(in_range(0.0, 1.0, "fraction of a spacing", false, false));
  m->callback([ma] { run_measure(*ma); });

  auto ia = std::make_shared<InvertArgs>();
  CLI::App* i = app.add_subcommand("invert", "window sweep and crack inversion of a saved state");
  add_common(i, *ia);
  std::string ratios;
  for (double r : default_window_ratios())
    ratios += fmt::format("{}{}", ratios.empty() ? "" : " ", r);
  i->add_option("--ratios", ia->ratios, fmt::format("R_w/2R values (default {})", ratios))
      ->check(positive("R_w/2R"));
  i->add_option("--tolerance", ia->tolerance,
                fmt::format("optimal window: error tolerance (default {})", ia->tolerance))
      ->check(non_negative("relative length error"));
  i->add_option("--phases", ia->phases,
                fmt::format("grid phases per window size (the error is their mean; 1: the "
                            "centred grid; default {})",
                            ia->phases))
      ->check(integer(1, static_cast<std::int64_t>(kMaxGridPhases), "grids per window size"));
  i->add_option("--spacing-factor", ia->spacing_factor,
                fmt::format("window spacing / R_w (2: tangent circles; below 2 the windows "
                            "overlap; default {})",
                            ia->spacing_factor))
      ->check(positive("spacing / R_w"));
  i->add_option("--threshold", ia->threshold,
                fmt::format("binarisation: {} (median - margin) or {} (default {})",
                            to_string(ThresholdMethod::matrix_margin),
                            to_string(ThresholdMethod::otsu), ia->threshold));
  i->add_option("--threshold-margin", ia->threshold_margin,
                fmt::format("margin below the matrix value (default {})", ia->threshold_margin))
      ->check(non_negative("coordination number"));
  i->callback([ia] { run_invert(*ia); });
}

}  // namespace demdfn::cli
