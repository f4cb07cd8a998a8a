// Laboratory test protocols on a built model: uniaxial tension (grip bands), uniaxial
// compression (two platens) and the Brazilian disc (a disc between two flat platens), loaded
// along an axis a (test.loading_axis: x, y (the default) or any angle from x). The protocol
// adds its platens or grips, drives them (with an optional rest period and a linear ramp of
// the loading speed), records the stress-strain curve, decides when to stop and when
// measurement stages are reached. Positions are read in the test's frame: the axial
// coordinate s = p . a and the lateral one q = p . n, n = (a_y, -a_x) (for loading along y,
// s = y and q = x). Conventions (docs/lab_tests.md): strains and stresses are signed in the
// loading sense (compression: shortening and compressive stress positive); the Brazilian
// "stress" is sigma_t = 2F / (pi D t).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lab/test_curve.hpp"
#include "lab/test_params.hpp"
#include "solver/model.hpp"

namespace demdfn {

class BinaryWriter;
class BinaryReader;

// The loading axis as a unit vector; exact for the axes x and y (so that loading along y
// computes what it computed before axes could be chosen).
Vec2 loading_axis_vector(double degrees);

struct LabGeometry {
  Vec2 axis{0.0, 1.0};          // a, the loading direction
  double q_min = 0, q_max = 0;  // lateral extent of the disks at set-up
  double s_min = 0, s_max = 0;  // axial extent of the disks at set-up
  double width = 0;             // sample width across the axis (rectangle) or diameter (disc), m
  double gauge_length = 0;      // length over which the platen strain is measured, m
  double platen_speed = 0;      // full speed of each platen or grip, m/s
  double gauge_q0 = 0, gauge_q1 = 0, gauge_s0 = 0, gauge_s1 = 0;  // central gauge region
  double gauge_area = 0;  // m^2: the gauge disks' cells (radical Voronoi cells at set-up)
  Vec2 lateral() const { return {axis.y, -axis.x}; }
  double axial_of(Vec2 p) const { return p.x * axis.x + p.y * axis.y; }
  double lateral_of(Vec2 p) const { return p.x * axis.y + p.y * -axis.x; }
  Vec2 point(double s, double q) const {  // the point at axial s, lateral q
    return {s * axis.x + q * axis.y, s * axis.y + q * -axis.x};
  }
  Vec2 along(double v) const {  // v a, with exact zeros
    return {axis.x == 0.0 ? 0.0 : v * axis.x, axis.y == 0.0 ? 0.0 : v * axis.y};
  }
};

// The radical Voronoi (Laguerre) cell of disk k among its neighbours (the plane's
// tessellation by power distance; in a regular packing the lattice cell), clipped to the square
// of side 2 reach around the disk: its area and the distance of its farthest corner from the
// disk's centre (a cell open to the outside, on the edge of a packing, reaches the square).
struct RadicalCell {
  double area = 0.0, farthest = 0.0;
};
RadicalCell radical_cell(const std::vector<Vec2>& centres, const std::vector<double>& radii,
                         std::size_t k, const std::vector<std::uint32_t>& neighbours, double reach);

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
  double gauge_axial_stress(const Model& model) const;
  void keep_closed_gauge_cells(const Model& model);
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
  std::uint64_t start_step_ = 0;                       // step at which the test was set up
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
