// `demdfn run`, `demdfn validate` and `demdfn docs config`.
#include <fmt/core.h>

#include <cstdint>

#include "commands.hpp"
#include "config/config_docs.hpp"
#include "config/config_parser.hpp"
#include "core/error.hpp"
#include "core/resources.hpp"
#include "core/step_limits.hpp"
#include "job/run_check.hpp"
#include "job/run_job.hpp"
#include "option_rules.hpp"
#include "stop_signal.hpp"

namespace demdfn::cli {

namespace {

void report(const RunJobResult& r, const std::string& folder) {
  if (r.status == RunJobStatus::stopped) {
    fmt::print(stderr,
               "stopped at step {}; checkpoint written. Continue with: demdfn run --resume {}\n",
               r.steps, folder);
    return;
  }
  fmt::print("finished: {} steps; outputs in {}\n", r.steps, folder);
}

}  // namespace

void add_run_commands(CLI::App& app) {
  auto* validate = app.add_subcommand("validate", "check a run configuration file and exit");
  auto validate_file = std::make_shared<std::string>();
  validate->add_option("config", *validate_file, "TOML run configuration")->required();
  add_memory_limit_option(validate);
  validate->callback([validate_file]() {
    const RunCheck check = validate_config_file(*validate_file);
    fmt::print("{}: valid: {}{} (memory limit {})\n", *validate_file, check.model.describe(),
               check.fractures > 0 ? fmt::format(", {} fractures", check.fractures) : "",
               format_bytes(memory_limit()));
  });

  auto* docs = app.add_subcommand("docs", "print generated documentation");
  docs->require_subcommand(1);
  docs->add_subcommand("config",
                       "the configuration reference (docs/config.md), from the key "
                       "descriptors")
      ->callback([] { fmt::print("{}", config_reference_markdown()); });

  auto* run = app.add_subcommand("run", "run one model from a TOML configuration file");
  struct Options {
    std::string config, out = "out", resume;
    int threads = 0;
    std::uint64_t checkpoint_every = 0;
    double time_limit = 0.0;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  run->add_option("config", o->config, "TOML run configuration (not with --resume)");
  run->add_option("--out,-o", o->out, fmt::format("output folder (created; default ./{})", o->out));
  run->add_option("--resume", o->resume, "continue the stopped run in this output folder");
  run->add_option("--threads,-j", o->threads,
                  "OpenMP threads (default: solver.threads, then all cores)")
      ->check(thread_count("0: solver.threads, then all cores"));
  run->add_option("--checkpoint-every", o->checkpoint_every,
                  fmt::format("steps between checkpoints (default: every {} % of the run, at "
                              "least {} steps)",
                              100 / kCheckpointsPerRun, kMinCheckpointInterval))
      ->check(integer(0, kMaxSteps, "steps; 0: automatic"));
  run->add_option("--time-limit", o->time_limit,
                  "wall-clock seconds after which the run checkpoints and stops")
      ->check(non_negative("seconds; 0: no limit"));
  add_memory_limit_option(run);
  run->add_flag("--quiet,-q", o->quiet, "no progress lines");
  run->callback([o]() {
    if (o->config.empty() == o->resume.empty())
      throw Error("run: give either a config file or --resume FOLDER (not both)");
    RunJobOptions options;
    options.threads = o->threads;
    options.checkpoint_interval = o->checkpoint_every;
    options.time_limit_seconds = o->time_limit;
    options.progress = !o->quiet;
    options.stop_requested = install_stop_signal();
    if (!o->resume.empty()) {
      report(resume_job(o->resume, options), o->resume);
    } else {
      options.out = o->out;
      report(run_job(load_config_file(o->config), options), o->out);
    }
  });
}

}  // namespace demdfn::cli
