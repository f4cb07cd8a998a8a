// Laboratory test protocols on a built model: uniaxial tension (grip bands), uniaxial
// compression (two platens) and the Brazilian disc (a disc between two flat platens), all
// loaded along y. The protocol adds its platens or grips, drives them (with an optional rest
// period and a linear ramp of the loading speed), records the stress-strain curve, decides
// when to stop and when measurement stages are reached. Conventions (docs/lab_tests.md):
// strains and stresses are signed in the loading sense (compression: shortening and
// compressive stress positive); the Brazilian "stress" is sigma_t = 2F / (pi D t).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lab/test_curve.hpp"
#include "lab/test_params.hpp"
#include "solver/model.hpp"

namespace demdfn {

class BinaryWriter;
class BinaryReader;

struct LabGeometry {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // extent of the disks at set-up
  double width = 0;         // sample width (rectangle) or diameter (disc), m
  double gauge_length = 0;  // length over which the platen strain is measured, m
  double platen_speed = 0;  // full speed of each platen or grip, m/s
  double gauge_x0 = 0, gauge_x1 = 0, gauge_y0 = 0, gauge_y1 = 0;  // central gauge region
};

// Called when a stage is reached, with the stage, the model in that state and the curve row.
using StageCallback = std::function<void(const StageParams&, const Model&, const CurveRow&)>;

class LabTest {
 public:
  LabTest(const TestParams& test, std::vector<StageParams> stages, double thickness);

  // Adds platens or grips to a freshly built model (which must have none) and sets their
  // initial velocities. Stages "initial" fire at the first step of loading.
  void set_up(Model& model);

  // Right after set_up (before the first step): fires "initial" stages when there is no rest
  // period, and keeps the initial state when pre-peak stages need a replay.
  void start(Model& model, const StageCallback& on_stage);

  // After every model step: drives the platens for the next step, records the curve, fires
  // stages; returns true when a stop criterion of the test is met.
  bool after_step(Model& model, const StageCallback& on_stage);

  // At the end of the run: fires the "peak", "pre_peak" (by replaying the run from its
  // initial state, which is deterministic) and "end" stages.
  void finish(const Model& model, const StageCallback& on_stage);

  const std::vector<CurveRow>& curve() const { return rows_; }
  CurveResults results() const;
  const LabGeometry& geometry() const { return geometry_; }
  const TestParams& config() const { return test_; }
  // sigma_t of the Brazilian test at the peak, 0 for other tests.
  double tensile_strength() const;

  void save(BinaryWriter& out) const;
  void load(BinaryReader& in);

 private:
  void drive(Model& model) const;  // platen velocities for the coming step
  CurveRow measure(const Model& model) const;
  double gauge_stress_yy(const Model& model) const;
  void record(Model& model, const StageCallback& on_stage);
  void replay_to(Model& model, std::uint64_t step) const;  // steps and drives, as the run
  std::uint64_t loading_steps(const Model& model) const;

  TestParams test_;
  std::vector<StageParams> stages_;
  std::vector<std::uint8_t> stage_done_;
  double thickness_ = 1.0;
  LabGeometry geometry_;
  void begin_loading(Model& model, const StageCallback& on_stage);
  void fire(StageParams::Kind kind, const Model& model, const CurveRow& row,
            const StageCallback& on_stage);

  Column<double> x0_, y0_;                             // disk positions at set-up (gauge reference)
  std::vector<std::uint32_t> bottom_band_, top_band_;  // tension: the grips' disks
  std::vector<std::uint32_t> gauge_;                   // disks in the gauge region
  std::vector<std::uint8_t> in_gauge_;                 // per disk: 1 when in the gauge region
  double area_per_disk_ = 0.0;    // sample area / disks: the gauge area is members x this
  std::uint64_t start_step_ = 0;  // step at which the test was set up
  std::vector<CurveRow> rows_;
  double peak_stress_ = 0.0;
  std::unique_ptr<Model> initial_;  // state when loading starts (for pre-peak replays)
  // A state at or before the highest stress so far, at most kPeakReplaySteps steps before
  // it: the peak stage replays the rest of the way (the run is deterministic). A copy of
  // the whole model at every new peak row cost about a tenth of the run's time.
  std::unique_ptr<Model> before_peak_;
  CurveRow peak_row_;
  bool initial_taken_ = false;
};

}  // namespace demdfn
