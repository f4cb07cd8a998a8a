#include "job/run_job.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>

#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "core/cpu_time.hpp"
#include "core/error.hpp"
#include "core/instruction_set.hpp"
#include "core/parallel.hpp"
#include "coupling/aperture_series.hpp"
#include "coupling/crack_aperture.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/fracture_io.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint.hpp"
#include "io/csv_writer.hpp"
#include "io/durable_file.hpp"
#include "io/vtk_writer.hpp"
#include "job/image_entries.hpp"
#include "job/run_check.hpp"
#include "job/run_state.hpp"
#include "lab/lab_test.hpp"
#include "measure/contact_counting.hpp"
#include "measure/window_layout.hpp"
#include "output/aperture_outputs.hpp"
#include "output/lab_outputs.hpp"
#include "output/model_summary.hpp"
#include "output/model_vtk.hpp"
#include "output/stage_outputs.hpp"
#include "output/state_tables.hpp"
#include "solver/model_builder.hpp"
#include "solver/runner.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

constexpr const char* kConfigFile = "config.toml";
constexpr const char* kCheckpointFile = "checkpoint.bin";
constexpr const char* kApertureFile = "fracture_apertures.csv";

// Appends timestamped lines to out/log.txt.
class RunLog {
 public:
  explicit RunLog(const fs::path& path) : out_(path, std::ios::app) {
    if (!out_) throw Error(fmt::format("cannot write log file '{}'", path.string()));
  }
  void line(const std::string& text) {
    out_ << text << '\n';
    out_.flush();
  }

 private:
  std::ofstream out_;
};

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "--";
  const auto s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, (s / 60) % 60)
                   : fmt::format("{}m{:02}s", s / 60, s % 60);
}

std::string progress_line(const RunProgress& p) {
  const double pct =
      p.target > 0 ? 100.0 * static_cast<double>(p.step) / static_cast<double>(p.target) : 100.0;
  return fmt::format(
      "step {}/{} ({:5.1f} %)  t = {:.4g} s  {}{:.0f} steps/s  ETA {}  unbalanced {:.2e}  cracks "
      "{}",
      p.step, p.target, pct, p.simulated_time, p.status.empty() ? "" : p.status + "  ",
      p.steps_per_second, format_duration(p.eta_seconds), p.unbalanced_force_ratio, p.cracks);
}

// Where the run's time went, per step: in the step's stages (solver/step_stages.hpp) and
// outside them (the test's records and stages, aperture rows, the guard, frames, checkpoints).
std::string profile_line(const StageTimes& t, std::uint64_t steps, double loop_seconds) {
  if (steps == 0) return "time per step: no step taken";
  const double per = 1e3 / static_cast<double>(steps);
  std::string stages;
  for (std::size_t s = 0; s < kStepStages; ++s)
    if (t.seconds[s] > 0.0)
      stages += fmt::format("{}{} {:.4f}", stages.empty() ? "" : ", ",
                            name_of(static_cast<StepStage>(s)), t.seconds[s] * per);
  return fmt::format(
      "time per step: {:.4f} ms, of which {:.4f} ms in the step ({}) and {:.4f} ms "
      "outside it ({} steps)",
      loop_seconds * per, t.total() * per, stages, (loop_seconds - t.total()) * per, steps);
}

struct Job : RunState {
  std::string config_text;         // resolved TOML, written to the run folder
  std::uint64_t config_print = 0;  // fingerprint of the resolved values (not of their source)
  fs::path out;
  PvdSeries series;
  std::vector<ApertureRow> aperture_rows;  // fracture_apertures.csv rows so far

  Job(Config c, fs::path folder) : RunState(std::move(c)), out(std::move(folder)), series(out) {
    config_text = to_toml(config);
    config_print = config_fingerprint(config);
  }

  void build_model_and_test() { build_run(run_image_builder(out)); }

  // A row per fracture of fracture_apertures.csv every aperture_interval steps (0: the test's
  // record_interval), and whenever `now` (start and end of the run).
  void sample_apertures(const Model& m, bool now) {
    if (coupling.fractures.empty()) return;
    const OutputParams& o = config.output;
    const std::uint64_t every =
        o.aperture_interval > 0 ? o.aperture_interval : config.test.record_interval;
    if (now || (every > 0 && m.step_count % every == 0))
      record_apertures(aperture_rows, m, coupling);
  }

  // The DFN (CSV and VTK) and, per fracture, what its insertion removed and its aperture now.
  void write_fracture_outputs() const {
    write_aperture_csv(out / kApertureFile, aperture_rows);
    write_aperture_png(out / "fracture_apertures.png", aperture_rows);
    write_fractures(fractures, (out / "fractures.csv").string());
    write_fractures(fractures, (out / "fractures.vtp").string());
    const ApertureReport apertures = measure_apertures(model, coupling);
    CsvWriter csv(out / "fracture_coupling.csv",
                  {"id", "removed_links", "joint_contacts", "joint_particles", "joint_pairs",
                   "mean_opening", "max_opening", "mean_slip", "max_abs_slip"});
    for (std::size_t k = 0; k < coupling.fractures.size(); ++k) {
      const FractureCoupling& f = coupling.fractures[k];
      const FractureAperture& a = apertures.fractures[k];
      csv.row(f.id, f.removed_links, f.joint_contacts, f.joint_particles, a.pairs, a.mean_opening,
              a.max_opening, a.mean_slip, a.max_abs_slip);
    }
    csv.close();
  }

  // Writes the contact state of a measurement stage into stages/<name>/.
  void save_stage(const StageParams& stage, const Model& state, const CurveRow& row) const {
    const fs::path dir = out / "stages" / stage.name;
    make_output_folder(dir, "stage folder");
    if (config.output.state_files) write_stage_state(dir, state);
    nlohmann::json j = {{"name", stage.name},
                        {"at", std::string(name_of(stage.kind))},
                        {"value", stage.value},
                        {"step", row.step},
                        {"time_s", row.time},
                        {"axial_strain", row.axial_strain},
                        {"axial_stress_pa", row.axial_stress},
                        {"cracks", state.cracks.size()}};
    // What the stage's measurements cost (the maps and the window sweep), reported beside
    // their results: thread CPU time does not count other models running meanwhile.
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_seconds();
    measure_stage(dir, state, stage.name);
    j["measure_cpu_seconds"] = thread_cpu_seconds() - cpu0;
    j["measure_wall_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    write_json(dir / "stage.json", j);
  }

  // The stage's contact state: particle and bond tables, VTK files and the binary state that
  // `demdfn measure` reads.
  void write_stage_state(const fs::path& dir, const Model& state) const {
    const auto counts = contact_counts(state);
    write_particles_csv(dir / "particles.csv", state, counts);
    write_bonds_csv(dir / "bonds.csv", state);
    write_particles_vtu(dir / "particles.vtu", state, counts);
    write_bonds_vtp(dir / "bonds.vtp", state);
    BinaryWriter w;
    state.save(w);
    CheckpointHeader h;
    h.config_fingerprint = config_print;
    h.step = state.step_count;
    write_checkpoint((dir / "state.bin").string(), h, w.bytes());
  }

  // The configured coordination-number measurements of one stage's state
  // (docs/coordination.md): a map per window size and, with fractures, the inversion sweep.
  void measure_stage(const fs::path& dir, const Model& state, const std::string& name) const {
    write_stage_measurements(dir, state, packed_domain(state, sample_domain()), fractures,
                             config.measure, name);
  }

  void save_checkpoint() const {
    BinaryWriter w;
    save(w);
    w.vector(aperture_rows);
    if (!coupling.fractures.empty()) write_aperture_csv(out / kApertureFile, aperture_rows);
    const auto streams = series.streams();
    w.value<std::uint64_t>(streams.size());
    for (const std::string& s : streams) {
      w.string(s);
      const auto& entries = series.entries(s);
      w.value<std::uint64_t>(entries.size());
      for (const auto& e : entries) {
        w.value(e.time);
        w.string(e.file);
      }
    }
    CheckpointHeader h;
    h.config_fingerprint = config_print;
    h.step = model.step_count;
    write_checkpoint((out / kCheckpointFile).string(), h, w.bytes());
  }

  void load_checkpoint() {
    const auto bytes = read_checkpoint((out / kCheckpointFile).string(), config_print);
    BinaryReader r(bytes.data(), bytes.size());
    load(r);
    r.vector(aperture_rows);
    const auto streams = r.value<std::uint64_t>();
    for (std::uint64_t k = 0; k < streams; ++k) {
      std::string stream;
      r.string(stream);
      const auto n = r.value<std::uint64_t>();
      for (std::uint64_t e = 0; e < n; ++e) {
        const double time = r.value<double>();
        std::string file;
        r.string(file);
        series.add(stream, time, out / file);
      }
    }
    if (!r.at_end()) throw Error("checkpoint: unexpected data after the job state");
  }

  void write_frame() { write_vtk_frame(out, model, contact_counts(model), series); }

  // Every output of a finished run but the summary, which is returned: written last
  // (commit_summary), it marks the folder complete.
  nlohmann::json write_final_outputs(double wall_seconds) const {
    if (config.output.state_files) {
      const auto counts = contact_counts(model);
      write_particles_csv(out / "particles.csv", model, counts);
      write_bonds_csv(out / "bonds.csv", model);
    }
    write_cracks_csv(out / "cracks.csv", model);
    if (!model.walls.empty()) write_walls_csv(out / "walls.csv", model);
    if (!model.grips.empty()) write_grips_csv(out / "grips.csv", model);
    nlohmann::json summary = model_summary(model);
    if (!config.dfn.empty()) {
      write_fracture_outputs();
      summary["fractures"] = fractures.size();
      summary["removed_links"] = coupling.removed_links;
      summary["joint_particles"] = summary["particles_joint"];
      summary["joint_contact_pairs"] = coupling.joint_contact_pairs;
    }
    std::vector<std::vector<Vec2>> traces;
    for (const Fracture& f : fractures.fractures) traces.push_back(f.points);
    write_cracks_png(out / "cracks.png", model, traces);
    if (lab) {
      write_curve_csv(out / "stress_strain.csv", lab->curve());
      write_curve_png(out / "stress_strain.png", *lab);
      summary["test"] = test_summary(*lab);
      const CurveResults r = lab->results();
      // Only what the record supports: no strength before a peak, no Poisson ratio outside
      // (-1, 0.5) (test.peak_reached, test.poisson_ratio_note say why).
      summary["youngs_modulus_pa"] = r.youngs_modulus;
      summary["poisson_ratio"] =
          r.poisson_valid ? nlohmann::json(r.poisson_ratio) : nlohmann::json();
      summary["test"]["poisson_ratio_fitted"] = r.poisson_ratio;
      summary["test"]["max_stress_pa"] = r.peak_stress;
      summary["peak_stress_pa"] = r.peak_reached ? nlohmann::json(r.peak_stress) : nlohmann::json();
      summary["strain_at_peak"] =
          r.peak_reached ? nlohmann::json(r.strain_at_peak) : nlohmann::json();
      if (config.test.kind == TestParams::Kind::brazilian)
        summary["tensile_strength_pa"] =
            r.peak_reached ? nlohmann::json(lab->tensile_strength()) : nlohmann::json();
    }
    summary["config"] = kConfigFile;
    summary["time_step"] = {{"automatic", build.automatic_time_step},
                            {"critical_s", build.critical_time_step},
                            {"critical_particle", build.critical_particle},
                            {"critical_rotational", build.critical_rotational},
                            {"safety", config.solver.safety},
                            {"density_scaling_factor", build.density_scaling_factor}};
    summary["wall_seconds"] = wall_seconds;
    summary["threads"] = thread_count();
    summary["state_hash"] = fmt::format("{:016x}", model.state_hash());
    return summary;
  }

  // Flushes every file of the folder to the disk, then writes summary.json durably: after a
  // power cut, a folder with a summary holds every output whole (docs/outputs.md).
  void commit_summary(const nlohmann::json& summary) const {
    sync_tree(out);
    write_json_durably(out / "summary.json", summary);
  }
};

RunJobResult execute(Job& job, const RunJobOptions& options, bool resumed) {
  const auto start = std::chrono::steady_clock::now();
  RunLog log(job.out / "log.txt");
  const bool tty = options.progress && isatty(fileno(stderr));
  log.line(
      fmt::format("{} at step {} with {} thread(s), {} kernels: {} particles, {} bonds, time step "
                  "{:.6g} s",
                  resumed ? "resumed" : "started", job.model.step_count, thread_count(),
                  name_of(kernel_instruction_set()), job.model.particles.size(),
                  job.model.bonds.size(), job.model.time_step));

  RunSchedule schedule;
  schedule.target_step = job.config.solver.steps;
  schedule.guard_interval = job.config.solver.guard_interval;
  schedule.frame_interval = job.config.output.vtk_interval;
  schedule.progress_interval = job.config.output.progress_interval;
  schedule.checkpoint_interval =
      options.checkpoint_interval > 0
          ? options.checkpoint_interval
          : std::max<std::uint64_t>(kMinCheckpointInterval,
                                    schedule.target_step / kCheckpointsPerRun);
  RunCallbacks cb;
  if (job.config.output.state_files) cb.on_frame = [&](const Model&) { job.write_frame(); };
  const StageCallback on_stage = [&](const StageParams& st, const Model& state,
                                     const CurveRow& row) {
    job.save_stage(st, state, row);
    log.line(fmt::format("stage '{}' ({}) saved at step {}: strain {:.4g}, stress {:.4g} Pa",
                         st.name, name_of(st.kind), row.step, row.axial_strain, row.axial_stress));
  };
  if (job.lab) {
    if (!resumed) job.lab->start(job.model, on_stage);
    cb.after_step = [&](Model& m) { return job.lab->after_step(m, on_stage); };
    cb.status = [&]() -> std::string {
      const auto& rows = job.lab->curve();
      if (rows.empty()) return "loading starts";
      return fmt::format("strain {:.4e}  stress {:.4g} MPa", rows.back().axial_strain,
                         rows.back().axial_stress * 1e-6);
    };
  }
  if (!job.coupling.fractures.empty()) {
    if (!resumed) job.sample_apertures(job.model, true);
    cb.after_step = [&job, test_step = cb.after_step](Model& m) {
      const bool stop = test_step && test_step(m);
      job.sample_apertures(m, stop);
      return stop;
    };
  }
  cb.on_checkpoint = [&](const Model&) { job.save_checkpoint(); };
  cb.on_progress = [&](const RunProgress& p) {
    const std::string text = progress_line(p);
    log.line(text);
    if (!options.progress) return;
    if (tty) {
      fmt::print(stderr, "\r{}\x1b[K", text);
      if (p.step >= p.target) fmt::print(stderr, "\n");
    } else {
      fmt::print(stderr, "{}\n", text);
    }
  };
  cb.stop_requested = [&]() {
    if (options.stop_requested && options.stop_requested()) return true;
    if (options.time_limit_seconds > 0.0) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return elapsed >= options.time_limit_seconds;
    }
    return false;
  };

  RunJobResult result;
  const std::uint64_t first_step = job.model.step_count;
  const auto loop_start = std::chrono::steady_clock::now();
  job.model.reset_stage_times();
  job.model.time_stages(true);
  try {
    const RunStatus status = run_model(job.model, schedule, cb);
    result.status = status == RunStatus::finished ? RunJobStatus::finished : RunJobStatus::stopped;
  } catch (const Error& e) {
    log.line(fmt::format("error: {}", e.what()));
    throw;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  job.model.time_stages(false);
  log.line(profile_line(
      job.model.stage_times(), job.model.step_count - first_step,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count()));
  result.steps = job.model.step_count;
  result.state_hash = job.model.state_hash();
  if (result.status == RunJobStatus::stopped) {
    if (tty) fmt::print(stderr, "\n");
    log.line(
        fmt::format("stopped at step {}; checkpoint written; continue with: demdfn run --resume {}",
                    job.model.step_count, job.out.string()));
    return result;
  }
  job.sample_apertures(job.model, true);
  if (job.lab) job.lab->finish(job.model, on_stage);
  const nlohmann::json summary = job.write_final_outputs(wall);
  if (job.config.output.state_files) {
    job.save_checkpoint();  // the final state, for measurements on the saved state
  } else {
    std::error_code ec;
    fs::remove(job.out / kCheckpointFile, ec);
  }
  job.commit_summary(summary);
  log.line(fmt::format("finished at step {} in {:.3g} s; state hash {:016x}", result.steps, wall,
                       result.state_hash));
  return result;
}

void apply_threads(const RunJobOptions& options, const Config& config) {
  set_thread_count(options.threads > 0 ? options.threads : config.solver.threads);
}

}  // namespace

RunJobResult run_job(const Config& config, const RunJobOptions& options) {
  check_run(config, false);  // before anything is written (the fractures are built below)
  apply_threads(options, config);
  make_output_folder(options.out);
  std::error_code ec;
  Job job(config, options.out);
  write_file_durably(job.out / kConfigFile, job.config_text);
  fs::remove(job.out / "log.txt", ec);
  fs::remove(job.out / kCheckpointFile, ec);
  fs::remove(job.out / "summary.json", ec);  // written again when this run finishes
  job.build_model_and_test();
  return execute(job, options, false);
}

RunJobResult resume_job(const fs::path& folder, RunJobOptions options) {
  const fs::path config_path = folder / kConfigFile;
  if (!fs::exists(config_path))
    throw Error(
        fmt::format("'{}' is not a demdfn run folder (no {})", folder.string(), kConfigFile));
  Config config = load_config_file(config_path.string());
  options.out = folder;
  apply_threads(options, config);
  Job job(config, folder);
  job.load_checkpoint();
  // The checkpoint holds what inserting the fractures did to the model; the fracture set
  // itself (for fractures.csv, the maps and the inversion) is built again from the config.
  if (!config.dfn.empty()) job.build_fracture_set(run_image_builder(folder));
  if (job.model.step_count >= config.solver.steps)
    throw Error(fmt::format("the run in '{}' is already complete (step {})", folder.string(),
                            job.model.step_count));
  return execute(job, options, true);
}

}  // namespace demdfn
