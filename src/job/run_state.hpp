// What a run of one config holds in memory, built as `demdfn run` builds it (the model, its
// fractures inserted, the test set up) and stepped as it steps it: run_job's Job is one, and a
// binding or a script holds one to step a run itself (RunSession) and reach the program's bits.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/fracture.hpp"
#include "lab/lab_test.hpp"
#include "solver/model.hpp"
#include "solver/model_builder.hpp"

namespace demdfn {

class BinaryWriter;
class BinaryReader;

struct RunState {
  Config config;
  Model model;
  BuildReport build;
  std::unique_ptr<LabTest> lab;  // when the config has a [test]
  FractureSet fractures;         // from the config's [[dfn]] entries
  CouplingReport coupling;       // what inserting them removed

  // The test (when the config has one) is made, not yet set up: build() or load() next.
  explicit RunState(Config c);

  // The sample's nominal domain (rectangle or disc).
  Domain sample_domain() const;
  // The fracture set of the [[dfn]] entries (image entries through `images`).
  void build_fracture_set(const ImageFractureBuilder& images);
  // Builds the model with the fractures inserted and the test set up (build_model's steps).
  void build_run(const ImageFractureBuilder& images);

  // The model, the build report, the test and the coupling (the head of a run's checkpoint).
  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);
};

// The fingerprint a checkpoint of `config` carries: of its resolved values, not their source.
std::uint64_t config_fingerprint(const Config& config);

// A run stepped by its caller: the test started before the first step, driven after each step,
// the divergence guard on the config's interval, exactly as run_job steps (same state hash after
// the same steps).
class RunSession {
 public:
  struct StageEvent {
    std::string name;
    std::uint64_t step = 0;
    double axial_strain = 0.0, axial_stress = 0.0;
  };

  // Builds the run; image entries write their pictures into `image_folder`.
  RunSession(Config config, const std::filesystem::path& image_folder);
  // Continues the run of a checkpoint written by checkpoint() or by `demdfn run`.
  RunSession(Config config, const std::filesystem::path& image_folder,
             const std::string& checkpoint_path);

  // Steps until the model's step counter is `target` or the test's stop criterion is met;
  // returns true when the test ended the run.
  bool advance_to(std::uint64_t target);
  // Fires the test's end stages ("peak", "pre_peak", "end"), once.
  void finish();
  // A checkpoint in run_job's format (no aperture rows, no frame series).
  void checkpoint(const std::string& path) const;

  RunState& state() { return state_; }
  const RunState& state() const { return state_; }
  bool test_ended() const { return ended_; }
  const std::vector<StageEvent>& stages() const { return stages_; }

 private:
  StageCallback on_stage();
  RunState state_;
  bool started_ = false, ended_ = false, finished_ = false;
  std::vector<StageEvent> stages_;
};

}  // namespace demdfn
