#include "job/run_state.hpp"

#include <algorithm>

#include "config/config_writer.hpp"
#include "core/error.hpp"
#include "coupling/aperture_series.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint.hpp"
#include "job/image_entries.hpp"
#include "solver/runner.hpp"

namespace demdfn {

RunState::RunState(Config c) : config(std::move(c)) {
  if (config.test.kind != TestParams::Kind::none)
    lab = std::make_unique<LabTest>(config.test, config.stages, config.sample.thickness);
}

Domain RunState::sample_domain() const {
  const SampleParams& s = config.sample;
  if (s.shape == SampleParams::Shape::disc)
    return Domain::circle({0.5 * s.diameter, 0.5 * s.diameter}, 0.5 * s.diameter);
  return Domain::rectangle(0.0, 0.0, s.width, s.height);
}

void RunState::build_fracture_set(const ImageFractureBuilder& images) {
  fractures = build_fractures(config.dfn, sample_domain(), images);
}

void RunState::build_run(const ImageFractureBuilder& images) {
  BuildSteps steps;
  if (!config.dfn.empty())
    steps.insert = [&](Model& m) {
      build_fracture_set(images);
      coupling = couple_fractures(m, fractures, CouplingOptions{});
    };
  if (lab) steps.boundary = [&](Model& m) { lab->set_up(m); };
  model = build_model(config, &build, steps);
}

void RunState::save(BinaryWriter& w) const {
  model.save(w);
  w.value(build);
  if (lab) lab->save(w);
  w.vector(coupling.fractures);
  w.vector(coupling.joint_pairs);
}

void RunState::load(BinaryReader& r) {
  model.load(r);
  r.value(build);
  if (lab) lab->load(r);
  r.vector(coupling.fractures);
  r.vector(coupling.joint_pairs);
  // The checkpoint keeps the joint pairs, not the report's totals: count them again (a link
  // crossing two fractures has a joint pair for each, and is one removed link).
  std::vector<std::int64_t> bonds;
  std::vector<std::uint64_t> contacts;
  for (const JointPair& jp : coupling.joint_pairs) {
    if (jp.bond >= 0)
      bonds.push_back(jp.bond);
    else
      contacts.push_back(Model::pair_key(jp.i, jp.j));
  }
  std::sort(bonds.begin(), bonds.end());
  std::sort(contacts.begin(), contacts.end());
  coupling.removed_links =
      static_cast<std::size_t>(std::unique(bonds.begin(), bonds.end()) - bonds.begin());
  coupling.joint_contact_pairs =
      static_cast<std::size_t>(std::unique(contacts.begin(), contacts.end()) - contacts.begin());
}

std::uint64_t config_fingerprint(const Config& config) {
  Config anonymous = config;
  anonymous.source.clear();
  return fingerprint(to_toml(anonymous));
}

RunSession::RunSession(Config config, const std::filesystem::path& image_folder)
    : state_(std::move(config)) {
  state_.build_run(run_image_builder(image_folder));
}

RunSession::RunSession(Config config, const std::filesystem::path& image_folder,
                       const std::string& checkpoint_path)
    : state_(std::move(config)), started_(true) {
  const auto bytes = read_checkpoint(checkpoint_path, config_fingerprint(state_.config));
  BinaryReader r(bytes.data(), bytes.size());
  state_.load(r);
  std::vector<ApertureRow> apertures;  // run_job's aperture rows and frame series: not kept
  r.vector(apertures);
  const auto streams = r.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < streams; ++k) {
    std::string text;
    r.string(text);
    const auto n = r.value<std::uint64_t>();
    for (std::uint64_t e = 0; e < n; ++e) {
      r.value<double>();
      r.string(text);
    }
  }
  if (!r.at_end()) throw Error("checkpoint: unexpected data after the job state");
  if (!state_.config.dfn.empty()) state_.build_fracture_set(run_image_builder(image_folder));
}

StageCallback RunSession::on_stage() {
  return [this](const StageParams& stage, const Model&, const CurveRow& row) {
    stages_.push_back({stage.name, row.step, row.axial_strain, row.axial_stress});
  };
}

bool RunSession::advance_to(std::uint64_t target) {
  if (ended_ || state_.model.step_count >= target) return ended_;
  const StageCallback stage = on_stage();
  if (state_.lab && !started_) state_.lab->start(state_.model, stage);
  started_ = true;
  RunSchedule schedule;
  schedule.target_step = target;
  schedule.guard_interval = state_.config.solver.guard_interval;
  RunCallbacks cb;
  if (state_.lab)
    cb.after_step = [&](Model& m) { return ended_ = state_.lab->after_step(m, stage); };
  run_model(state_.model, schedule, cb);
  return ended_;
}

void RunSession::finish() {
  if (finished_ || !state_.lab) return;
  finished_ = true;
  state_.lab->finish(state_.model, on_stage());
}

void RunSession::checkpoint(const std::string& path) const {
  BinaryWriter w;
  state_.save(w);
  w.vector(std::vector<ApertureRow>{});
  w.value<std::uint64_t>(0);  // frame series
  CheckpointHeader h;
  h.config_fingerprint = config_fingerprint(state_.config);
  h.step = state_.model.step_count;
  write_checkpoint(path, h, w.bytes());
}

}  // namespace demdfn
