// `demdfn study` (the paper's studies, docs/studies.md) and `demdfn recommend` (which window
// radius to use). The callbacks turn options into StudySettings / a RecommendationQuery and
// call the library; bad values throw demdfn::Error (printed by main, exit code 1).
#include <fmt/core.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "core/error.hpp"
#include "inversion/sweep_rules.hpp"
#include "option_rules.hpp"
#include "output/model_summary.hpp"
#include "stop_signal.hpp"
#include "study/mpi_launch.hpp"
#include "study/mpi_queue.hpp"
#include "study/recommendation.hpp"
#include "study/study.hpp"

namespace demdfn::cli {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("--config '{}': cannot open the file", path));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ConfigValue numbers_value(const std::vector<double>& v) {
  std::vector<ConfigValue> items;
  for (double x : v) items.push_back(ConfigValue::of(x));
  return ConfigValue::array(std::move(items));
}

// --loading-axis: "x", "y" or a number of degrees (anything else is left to the key's rule).
ConfigValue axis_value(const std::string& text) {
  char* end = nullptr;
  const double degrees = std::strtod(text.c_str(), &end);
  if (text != "x" && text != "y" && end != text.c_str() && *end == '\0')
    return ConfigValue::of(degrees);
  return ConfigValue::of(text);
}

struct StudyArgs {
  std::string name = "paper", out, config, packing, image, traces, shard;
  std::string flip_y = "auto";
  std::vector<std::string> set, arrangements;
  std::vector<double> lengths, angles, windows, maps, crop;
  std::optional<double> radius, strain_rate;
  std::optional<std::size_t> grid_phases;
  std::string loading_axis;
  int jobs = 0, threads_per_rank = 0;
  std::size_t realisations = 1;
  bool quick = false, keep_states = false, binary_image = false, quiet = false, collect = false;
};

StudySettings settings_from(const StudyArgs& a, const std::vector<StudyKind>& kinds) {
  StudySettings s;
  s.quick = a.quick;
  s.keep_states = a.keep_states;
  s.realisations = a.realisations;
  s.lengths = a.lengths;
  s.dips = a.angles;
  for (const std::string& name : a.arrangements)
    s.arrangements.push_back(parse_double_arrangement(name));
  if (!a.config.empty()) s.overrides.emplace_back(read_text(a.config), a.config);
  // Command-line shortcuts are typed values at their keys, applied before the --set values.
  if (a.radius)
    s.overrides.push_back(
        ConfigLayer::value("packing.radius", ConfigValue::of(*a.radius), "--particle-radius"));
  if (!a.packing.empty())
    s.overrides.push_back(
        ConfigLayer::value("packing.type", ConfigValue::of(a.packing), "--packing"));
  if (a.strain_rate)
    s.overrides.push_back(
        ConfigLayer::value("test.strain_rate", ConfigValue::of(*a.strain_rate), "--strain-rate"));
  if (a.grid_phases)
    s.overrides.push_back(ConfigLayer::value(
        "measure.grid_phases", ConfigValue::of(static_cast<std::int64_t>(*a.grid_phases)),
        "--grid-phases"));
  if (!a.loading_axis.empty())
    s.overrides.push_back(
        ConfigLayer::value("test.loading_axis", axis_value(a.loading_axis), "--loading-axis"));
  if (!a.windows.empty()) {
    std::vector<double> w = a.windows;
    std::sort(w.begin(), w.end());
    s.overrides.push_back(
        ConfigLayer::value("measure.window_ratios", numbers_value(w), "--windows"));
  }
  if (!a.maps.empty())
    s.overrides.push_back(
        ConfigLayer::value("measure.map_ratios", numbers_value(a.maps), "--map-windows"));
  for (const std::string& text : a.set) s.overrides.push_back(toml_assignment_layer(text));
  if (!a.crop.empty() && a.crop.size() != 4)
    throw Error("--crop: expected four numbers x0,y0,x1,y1");
  const bool case_1_only = kinds.size() == 1 && kinds.front() == StudyKind::case_1;
  CaseSource& traces_case = case_1_only ? s.case_1 : s.case_2;
  s.case_1.image = a.image;
  s.case_1.binary_image = a.binary_image;
  traces_case.traces = a.traces;
  traces_case.flip_y = parse_flip_y(a.flip_y);
  if (a.crop.size() == 4)
    traces_case.crop = std::array<double, 4>{a.crop[0], a.crop[1], a.crop[2], a.crop[3]};
  return s;
}

std::vector<StudyKind> kinds_of(const std::string& name) {
  if (name == "paper") return paper_studies();
  if (const auto k = study_kind_from_name(name)) return {*k};
  throw Error(fmt::format(
      "study: unknown study '{}'; expected single-crack, double-crack, case-1, case-2 or paper",
      name));
}

// What a finished invocation prints, and its failure (exit code 1) when models failed or,
// collecting, are missing.
void report_result(const StudyArgs& a, const StudyRunResult& r, const fs::path& out) {
  if (r.stopped) {
    fmt::print(stderr, "stopped; finished models are kept. Continue with the same command.\n");
    return;
  }
  if (!a.shard.empty()) {
    fmt::print(
        "study {}: shard {}: {} of {} models ({:.0f} % of the estimated work) in {:.0f} s; "
        "once every shard is done: demdfn study ... --collect\n",
        a.name, a.shard, r.shard_models, r.models, 100.0 * r.shard_work_fraction, r.wall_seconds);
  } else {
    fmt::print("study {}: {} models in {:.0f} s; report: {}\n", a.name, r.models, r.wall_seconds,
               (out / "REPORT.md").string());
  }
  if (!r.missing.empty()) {
    std::string names;
    const std::size_t shown = std::min<std::size_t>(r.missing.size(), 10);
    for (std::size_t k = 0; k < shown; ++k) names += (k ? ", " : "") + r.missing[k];
    if (shown < r.missing.size()) names += fmt::format(" and {} more", r.missing.size() - shown);
    throw Error(fmt::format(
        "--collect: {} of {} models have no finished run ({}); run their shards (or the study "
        "without --collect) and collect again",
        r.missing.size(), r.models, names));
  }
  if (r.failed > 0)
    throw Error(fmt::format("{} model(s) failed; see their log.txt{}", r.failed,
                            a.shard.empty() ? " and " + (out / "REPORT.md").string() : ""));
}

void run_study_command(const StudyArgs& a) {
  const std::vector<StudyKind> kinds = kinds_of(a.name);
  const fs::path out = a.out.empty() ? fs::path("study-" + a.name) : fs::path(a.out);
  if (a.collect && !a.shard.empty()) throw Error("study: --collect and --shard exclude each other");
  StudyRunOptions options;
  options.jobs = a.jobs;
  options.progress = !a.quiet;
  options.stop_requested = install_stop_signal();
  options.collect = a.collect;
  if (!a.shard.empty()) options.shard = parse_shard(a.shard);
  // Without MPI built in, a launch of one process is a plain run; of several, an error.
  const std::optional<MpiLaunch> launch = mpi_launch();
  if (!launch || (!mpi_built_in() && !launch->several_processes())) {
    if (a.threads_per_rank > 0)
      throw Error("--threads-per-rank: only for a study started by mpirun; use --jobs");
    report_result(a, run_studies(kinds, settings_from(a, kinds), out, options), out);
    return;
  }
  if (a.jobs > 0)
    throw Error(
        "--jobs: under mpirun each rank runs one model at a time; use -n and "
        "--threads-per-rank");
  MpiStudySession mpi;
  MpiQueueOptions mo{a.threads_per_rank, !a.quiet, options.stop_requested};
  if (mpi.rank() != 0) {
    mpi.serve(mo);
    return;
  }
  options.runner_label = fmt::format("on {} MPI ranks of {} OpenMP thread(s)", mpi.size(),
                                     mpi.threads_for(a.threads_per_rank));
  options.runner = [&](const std::vector<QueuedModel>& models) { return mpi.run(models, mo); };
  report_result(a, run_studies(kinds, settings_from(a, kinds), out, options), out);
}

void add_study(CLI::App& app) {
  auto* c = app.add_subcommand(
      "study",
      "run one of the paper's studies, or all of them (paper): models, figures, REPORT.md");
  auto a = std::make_shared<StudyArgs>();
  c->add_option("STUDY", a->name,
                "single-crack | double-crack | case-1 | case-2 | paper (default: all four)");
  c->add_option("--out,-o", a->out,
                "output folder (default: ./study-STUDY); a rerun reuses finished models");
  c->add_flag("--quick", a->quick,
              "the small variant: fewer and smaller models, fewer windows (a fast check)");
  c->add_option("--jobs,-j", a->jobs, "models run at once (default: one per core)")
      ->check(thread_count("models at once; 0: one per core"));
  c->add_option("--config", a->config,
                "TOML file merged over the study's preset (any run-config keys except [[dfn]])");
  c->add_option(
      "--set", a->set,
      "KEY=VALUE merged over the preset, e.g. material.bond.tensile_strength=30e6 (repeatable)");
  c->add_option("--particle-radius", a->radius,
                "disk radius R (m); shorthand for --set packing.radius=R")
      ->check(positive("m"));
  c->add_option("--packing", a->packing, "hexagonal | square | polydisperse");
  c->add_option("--lengths", a->lengths, "crack lengths (m), e.g. 0.02,0.03")
      ->delimiter(',')
      ->check(positive("m"));
  c->add_option("--angles", a->angles, "dip angles (degrees), e.g. 0,15,30,45")
      ->delimiter(',')
      ->check(in_range(-180.0, 180.0, "degrees from the x axis"));
  c->add_option("--arrangements", a->arrangements, "double cracks: distant,collinear,stacked")
      ->delimiter(',');
  c->add_option("--windows", a->windows, "window sizes R_w/2R swept, e.g. 0.5,0.6,0.7")
      ->delimiter(',')
      ->check(positive("R_w/2R"));
  c->add_option("--map-windows", a->maps, "window sizes R_w/2R whose coordination maps are drawn")
      ->delimiter(',')
      ->check(positive("R_w/2R"));
  c->add_option("--strain-rate", a->strain_rate, "axial strain rate of the test (1/s)")
      ->check(positive("1/s"));
  c->add_option("--realisations", a->realisations,
                "crack studies: packings per crack configuration (random packings: seeds "
                "packing.seed, +1, ...); their error draws are pooled")
      ->check(integer(1, 1000000, "a count"));
  c->add_option("--loading-axis", a->loading_axis,
                "load along x, y (default) or an angle in degrees from x (shorthand for --set "
                "test.loading_axis=...); the projection figure tests the paper's claim with it");
  c->add_option("--grid-phases", a->grid_phases,
                "grids per window size (shorthand for --set measure.grid_phases=K)")
      ->check(integer(1, static_cast<std::int64_t>(kMaxGridPhases), "grids per window size"));
  c->add_option("--image", a->image,
                "case 1: a picture of fractures (default: demdfn's example image)");
  c->add_flag("--binary-image", a->binary_image, "case 1: the picture is a binary fracture map");
  c->add_option(
      "--traces", a->traces,
      "case 2 (or case 1 when run alone): a fracture-trace file, e.g. FracPaQ's SD11A.txt");
  c->add_option("--crop", a->crop, "trace map: x0,y0,x1,y1 in the file's units")
      ->delimiter(',')
      ->check(finite("the file's units"));
  c->add_option("--flip-y", a->flip_y,
                "trace map: auto (mirror image-like maps whose y points down, e.g. FracPaQ; keep "
                "GIS maps), yes or no")
      ->capture_default_str();
  c->add_flag("--keep-states", a->keep_states,
              "keep every model's state files (CSV/VTK, stage states)");
  c->add_flag("--quiet,-q", a->quiet, "no progress lines");
  c->add_option("--shard", a->shard,
                "K/N: run only the K-th of N shards of equal estimated work (job arrays); no "
                "reports (see --collect)");
  c->add_flag("--collect", a->collect,
              "run nothing: tables, figures and reports from the model folders (after the "
              "shards), naming the models still missing");
  c->add_option("--threads-per-rank", a->threads_per_rank,
                "under mpirun: OpenMP threads of each rank's model (default: the rank's share of "
                "its node's cores)")
      ->check(thread_count("threads per rank"));
  add_memory_limit_option(c);
  c->callback([a]() { run_study_command(*a); });
}

// The study folder of `recommend --run` without --out.
constexpr const char* kRecommendStudyFolder = "recommend-study";

void add_recommend(CLI::App& app) {
  auto* c = app.add_subcommand(
      "recommend", "which measurement-window radius to use for a particle radius and crack length");
  struct Args {
    double radius = 0.0, length = 0.0;
    std::string arrangement = "single", table, stage, out, json;
    std::optional<double> dip;
    bool run = false;
  };
  auto a = std::make_shared<Args>();
  c->add_option("--particle-radius", a->radius, "disk radius R (m)")
      ->required()
      ->check(positive("m"));
  c->add_option("--crack-length", a->length, "expected crack length L (m)")
      ->required()
      ->check(positive("m"));
  c->add_option("--arrangement", a->arrangement,
                fmt::format("single | distant | collinear | stacked (default {})", a->arrangement));
  c->add_option("--dip", a->dip, "crack dip angle (degrees); default: the safest over all dips")
      ->check(in_range(0.0, 90.0,
                       "degrees from the x axis, as the table's dips; a crack at 180 - dip is "
                       "its mirror image"));
  c->add_option("--table", a->table,
                "optimal_windows.csv of a study (default: the table shipped with demdfn)");
  c->add_option("--stage", a->stage, "measurement stage in the table (default: its first)");
  c->add_flag("--run", a->run,
              "run a small study for this R and L now (four dips, or --dip) and answer from it");
  c->add_option("--out", a->out,
                fmt::format("with --run: the study folder (default ./{})", kRecommendStudyFolder));
  c->add_option("--json", a->json, "also write the answer and its evidence as JSON to this file");
  c->callback([a]() {
    RecommendationQuery q{a->radius, a->length, a->arrangement, a->dip, a->stage};
    std::vector<OptimalWindowRow> table;
    std::string source;
    if (a->run) {
      if (!(a->radius > 0.0) || !(a->length > 0.0))
        throw Error("recommend: --particle-radius and --crack-length must be positive");
      const bool single = a->arrangement == "single";
      StudySettings s;
      s.lengths = {a->length};
      if (a->dip) s.dips = {*a->dip};
      if (!single) s.arrangements = {parse_double_arrangement(a->arrangement)};
      // The paper's proportions: R as given, the crack 30 % of the sample side.
      const double side = std::max(a->length / 0.3, 40.0 * a->radius);
      s.overrides.push_back(
          ConfigLayer::value("packing.radius", ConfigValue::of(a->radius), "--particle-radius"));
      s.overrides.push_back(ConfigLayer::value("sample.width", ConfigValue::of(side), "recommend"));
      s.overrides.push_back(
          ConfigLayer::value("sample.height", ConfigValue::of(side), "recommend"));
      const fs::path out = a->out.empty() ? fs::path(kRecommendStudyFolder) : fs::path(a->out);
      StudyRunOptions options;
      options.stop_requested = install_stop_signal();
      const StudyRunResult r = run_studies(
          {single ? StudyKind::single_crack : StudyKind::double_crack}, s, out, options);
      if (r.stopped)
        throw Error("recommend: the study was stopped; run the same command again to continue");
      source = (out / "optimal_windows.csv").string();
      table = read_optimal_windows(source);
    } else if (!a->table.empty()) {
      source = a->table;
      table = read_optimal_windows(source);
    } else {
      source = shipped_table_name();
      table = shipped_optimal_windows();
    }
    const Recommendation rec = recommend_window(table, q);
    fmt::print("{}table: {}\n", describe(rec), source);
    if (!a->json.empty()) {
      nlohmann::json j = to_json(rec);
      j["table"] = source;
      write_json(a->json, j);
    }
  });
}

}  // namespace

void add_study_commands(CLI::App& app) {
  add_study(app);
  add_recommend(app);
}

}  // namespace demdfn::cli
