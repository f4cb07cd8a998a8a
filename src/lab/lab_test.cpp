#include "lab/lab_test.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/binary_stream.hpp"
#include "solver/model_builder.hpp"

namespace demdfn {

namespace {

using Kind = TestParams::Kind;

// Fraction of the segment (x0, y0)-(x1, y1) inside the box [bx0, bx1] x [by0, by1]
// (Liang-Barsky clipping).
double segment_fraction_in_box(double x0, double y0, double x1, double y1, double bx0, double by0,
                               double bx1, double by1) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - bx0, bx1 - x0, y0 - by0, by1 - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return 0.0;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return 0.0;
  }
  return t1 - t0;
}

// The most steps the peak stage replays from the state kept before the peak (LabTest::
// before_peak_): a copy of the model costs about as much as 2 to 3 steps.
constexpr std::uint64_t kPeakReplaySteps = 100;

bool has_stage(const std::vector<StageParams>& stages, StageParams::Kind kind) {
  return std::any_of(stages.begin(), stages.end(),
                     [&](const StageParams& s) { return s.kind == kind; });
}

void save_optional_model(BinaryWriter& out, const std::unique_ptr<Model>& m) {
  out.value<std::uint8_t>(m ? 1 : 0);
  if (m) m->save(out);
}

void load_optional_model(BinaryReader& in, std::unique_ptr<Model>& m) {
  if (in.value<std::uint8_t>() == 0) {
    m.reset();
    return;
  }
  m = std::make_unique<Model>();
  m->load(in);
}

}  // namespace

LabTest::LabTest(const TestParams& test, std::vector<StageParams> stages, double thickness)
    : test_(test),
      stages_(std::move(stages)),
      stage_done_(stages_.size(), 0),
      thickness_(thickness) {
  if (test_.kind == Kind::none) throw Error("lab test: no test type given");
}

void LabTest::set_up(Model& m) {
  if (!m.walls.empty() || !m.grips.empty())
    throw Error("lab test: the model already has walls or grips; a test adds its own");
  const auto& P = m.particles;
  if (P.size() == 0) throw Error("lab test: the model has no particles");
  LabGeometry& g = geometry_;
  g.x_min = g.y_min = 1e300;
  g.x_max = g.y_max = -1e300;
  for (std::size_t p = 0; p < P.size(); ++p) {
    g.x_min = std::min(g.x_min, P.x[p] - P.radius[p]);
    g.x_max = std::max(g.x_max, P.x[p] + P.radius[p]);
    g.y_min = std::min(g.y_min, P.y[p] - P.radius[p]);
    g.y_max = std::max(g.y_max, P.y[p] + P.radius[p]);
  }
  g.width = g.x_max - g.x_min;
  const double height = g.y_max - g.y_min;
  if (test_.kind == Kind::tension) {
    const double band = test_.grip_thickness * 2.0 * m.mean_radius();
    if (2.0 * band >= height)
      throw Error(fmt::format(
          "lab test: grip bands of {} m each leave no free length in a sample {} m high "
          "(lower test.grip_thickness)",
          band, height));
    GripParams bottom{
        "bottom", -1e300, 1e300, g.y_min - 1.0, g.y_min + band, {}, test_.grip_lateral_free};
    GripParams top{
        "top", -1e300, 1e300, g.y_max - band, g.y_max + 1.0, {}, test_.grip_lateral_free};
    apply_grips(m, {bottom, top});
    for (std::size_t p = 0; p < P.size(); ++p) {
      if (P.group[p] == 0) bottom_band_.push_back(static_cast<std::uint32_t>(p));
      if (P.group[p] == 1) top_band_.push_back(static_cast<std::uint32_t>(p));
    }
    g.gauge_length = height - 2.0 * band;
  } else {
    // Platens a little wider than the sample so that it can expand under them.
    const double margin = 0.5 * g.width;
    Wall bottom, top;
    bottom.name = "bottom_platen";
    bottom.p1 = {g.x_min - margin, g.y_min};
    bottom.p2 = {g.x_max + margin, g.y_min};
    top.name = "top_platen";
    top.p1 = {g.x_max + margin, g.y_max};
    top.p2 = {g.x_min - margin, g.y_max};
    bottom.friction = top.friction = test_.platen_friction;
    m.walls = {bottom, top};
    g.gauge_length = height;
  }
  g.platen_speed =
      test_.platen_velocity ? *test_.platen_velocity : 0.5 * test_.strain_rate * g.gauge_length;
  // Central gauge region: the middle half in each direction.
  g.gauge_x0 = g.x_min + 0.25 * g.width;
  g.gauge_x1 = g.x_max - 0.25 * g.width;
  g.gauge_y0 = g.y_min + 0.25 * height;
  g.gauge_y1 = g.y_max - 0.25 * height;
  in_gauge_.assign(P.size(), 0);
  for (std::size_t p = 0; p < P.size(); ++p)
    if (P.x[p] > g.gauge_x0 && P.x[p] < g.gauge_x1 && P.y[p] > g.gauge_y0 && P.y[p] < g.gauge_y1) {
      gauge_.push_back(static_cast<std::uint32_t>(p));
      in_gauge_[p] = 1;
    }
  const double sample_area = test_.kind == Kind::brazilian
                                 ? 0.25 * 3.14159265358979323846 * g.width * g.width
                                 : g.width * height;
  area_per_disk_ = sample_area / static_cast<double>(P.size());
  x0_ = P.x;
  y0_ = P.y;
  start_step_ = m.step_count;
  m.request_rebuild();
  drive(m);
}

std::uint64_t LabTest::loading_steps(const Model& m) const {
  return m.step_count - start_step_;
}

void LabTest::drive(Model& m) const {
  const std::uint64_t k = loading_steps(m);
  double speed = 0.0;
  if (k >= test_.equilibration_steps) {
    const double ramp = test_.ramp_steps == 0
                            ? 1.0
                            : std::min(1.0, static_cast<double>(k - test_.equilibration_steps + 1) /
                                                static_cast<double>(test_.ramp_steps));
    speed = ramp * geometry_.platen_speed;
  }
  if (test_.kind == Kind::tension) {
    m.grips[0].vy = -speed;
    m.grips[1].vy = speed;
    for (std::uint32_t p : bottom_band_) m.particles.vy[p] = -speed;
    for (std::uint32_t p : top_band_) m.particles.vy[p] = speed;
  } else {
    m.walls[0].velocity = {0.0, speed};
    m.walls[1].velocity = {0.0, -speed};
  }
}

CurveRow LabTest::measure(const Model& m) const {
  const auto& P = m.particles;
  CurveRow row;
  row.step = m.step_count;
  row.time = m.time;
  const double sign = test_.kind == Kind::tension ? 1.0 : -1.0;  // loading sense
  double opening = 0.0;  // increase of the distance between the loading ends
  if (test_.kind == Kind::tension) {
    const std::uint32_t b = bottom_band_.front(), t = top_band_.front();
    opening = (P.y[t] - y0_[t]) - (P.y[b] - y0_[b]);
    row.force_top = -m.grips[1].force_y;    // the sample pulls the top band down
    row.force_bottom = m.grips[0].force_y;  // and the bottom band up
  } else {
    opening = (m.walls[1].p1.y - geometry_.y_max) - (m.walls[0].p1.y - geometry_.y_min);
    row.force_top = m.walls[1].force.y;      // disks push the top platen up
    row.force_bottom = -m.walls[0].force.y;  // and the bottom platen down
  }
  row.axial_strain = sign * opening / geometry_.gauge_length;
  const double force = 0.5 * (row.force_top + row.force_bottom);
  row.axial_stress = test_.kind == Kind::brazilian
                         ? brazilian_tensile_strength(force, geometry_.width, thickness_)
                         : force / (geometry_.width * thickness_);
  std::vector<double> x0, ux, y0, uy;
  for (std::uint32_t p : gauge_) {
    x0.push_back(x0_[p]);
    ux.push_back(P.x[p] - x0_[p]);
    y0.push_back(y0_[p]);
    uy.push_back(P.y[p] - y0_[p]);
  }
  row.gauge_axial_strain = sign * fitted_slope(y0, uy);
  row.gauge_axial_stress = sign * gauge_stress_yy(m);
  row.gauge_lateral_strain = sign * fitted_slope(x0, ux);
  for (const CrackEvent& c : m.cracks)
    (c.mode == BondState::broken_shear ? row.broken_shear : row.broken_tension)++;
  return row;
}

double LabTest::gauge_stress_yy(const Model& m) const {
  // Love formula over the gauge box, tension positive: sigma_yy = (1/A) sum f_y l_y w, with
  // f the pair force on i, l = x_j - x_i and w the fraction of the branch segment inside the
  // box (exact for a homogeneous lattice whatever the box's position).
  const auto& P = m.particles;
  const LabGeometry& g = geometry_;
  double sum = 0.0;
  // A segment wholly outside the box by more than this has no fraction in it (the clipping
  // then gives none, far above its rounding) and is skipped without clipping: same sum.
  const double margin = 1e-9 * (g.gauge_x1 - g.gauge_x0 + g.gauge_y1 - g.gauge_y0);
  auto add = [&](std::int32_t i, std::int32_t j, const PairForce& f) {
    const double xi = P.x[i], yi = P.y[i], xj = P.x[j], yj = P.y[j];
    if (std::max(xi, xj) < g.gauge_x0 - margin || std::min(xi, xj) > g.gauge_x1 + margin ||
        std::max(yi, yj) < g.gauge_y0 - margin || std::min(yi, yj) > g.gauge_y1 + margin)
      return;
    const double w =
        segment_fraction_in_box(xi, yi, xj, yj, g.gauge_x0, g.gauge_y0, g.gauge_x1, g.gauge_y1);
    if (w > 0.0) sum += w * f.fy * (yj - yi);
  };
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.state[k] == BondState::intact) add(m.bonds.i[k], m.bonds.j[k], m.bonds.force[k]);
  for (std::size_t k = 0; k < m.contacts.size(); ++k)
    if (m.contacts.fn[k] > 0.0) add(m.contacts.i[k], m.contacts.j[k], m.contacts.force[k]);
  const double area = (g.gauge_x1 - g.gauge_x0) * (g.gauge_y1 - g.gauge_y0) * thickness_;
  return area > 0.0 ? sum / area : 0.0;
}

void LabTest::fire(StageParams::Kind kind, const Model& m, const CurveRow& row,
                   const StageCallback& on_stage) {
  for (std::size_t s = 0; s < stages_.size(); ++s) {
    if (stages_[s].kind != kind || stage_done_[s]) continue;
    stage_done_[s] = 1;
    if (on_stage) on_stage(stages_[s], m, row);
  }
}

void LabTest::begin_loading(Model& m, const StageCallback& on_stage) {
  initial_taken_ = true;
  if (has_stage(stages_, StageParams::Kind::pre_peak)) initial_ = std::make_unique<Model>(m);
  fire(StageParams::Kind::initial, m, measure(m), on_stage);
}

void LabTest::start(Model& m, const StageCallback& on_stage) {
  if (test_.equilibration_steps == 0 && !initial_taken_) begin_loading(m, on_stage);
}

void LabTest::record(Model& m, const StageCallback& on_stage) {
  const CurveRow row = measure(m);
  rows_.push_back(row);
  if (row.axial_stress > peak_stress_) {
    peak_stress_ = row.axial_stress;
    peak_row_ = row;
    if (has_stage(stages_, StageParams::Kind::peak) &&
        (!before_peak_ || m.step_count >= before_peak_->step_count + kPeakReplaySteps)) {
      if (!before_peak_) before_peak_ = std::make_unique<Model>();
      *before_peak_ = m;
    }
  }
  for (std::size_t s = 0; s < stages_.size(); ++s) {
    if (stage_done_[s]) continue;
    const StageParams& st = stages_[s];
    const bool reached = (st.kind == StageParams::Kind::strain && row.axial_strain >= st.value) ||
                         (st.kind == StageParams::Kind::post_peak && peak_stress_ > 0.0 &&
                          row.step > peak_row_.step && row.axial_stress <= st.value * peak_stress_);
    if (!reached) continue;
    stage_done_[s] = 1;
    if (on_stage) on_stage(st, m, row);
  }
}

bool LabTest::after_step(Model& m, const StageCallback& on_stage) {
  const std::uint64_t k = loading_steps(m);
  drive(m);
  if (!initial_taken_ && k >= test_.equilibration_steps) begin_loading(m, on_stage);
  if (k % test_.record_interval != 0) return false;
  record(m, on_stage);
  const CurveRow& row = rows_.back();
  if (test_.max_strain > 0.0 && row.axial_strain >= test_.max_strain) return true;
  return test_.post_peak_fraction > 0.0 && peak_stress_ > 0.0 && row.step > peak_row_.step &&
         row.axial_stress < test_.post_peak_fraction * peak_stress_;
}

void LabTest::replay_to(Model& m, std::uint64_t step) const {
  while (m.step_count < step) {
    m.step();
    drive(m);
  }
}

void LabTest::finish(const Model& m, const StageCallback& on_stage) {
  if (before_peak_) {
    Model peak = *before_peak_;
    replay_to(peak, peak_row_.step);
    fire(StageParams::Kind::peak, peak, peak_row_, on_stage);
  }
  for (std::size_t s = 0; s < stages_.size(); ++s) {
    const StageParams& st = stages_[s];
    if (st.kind != StageParams::Kind::pre_peak || stage_done_[s] || !initial_ ||
        peak_stress_ <= 0.0)
      continue;
    // The first recorded row at or above the fraction of the peak, before the peak.
    const auto it = std::find_if(rows_.begin(), rows_.end(), [&](const CurveRow& r) {
      return r.step <= peak_row_.step && r.axial_stress >= st.value * peak_stress_;
    });
    if (it == rows_.end()) continue;
    Model replay = *initial_;
    replay_to(replay, it->step);
    stage_done_[s] = 1;
    if (on_stage) on_stage(st, replay, measure(replay));
  }
  fire(StageParams::Kind::end, m, measure(m), on_stage);
}

CurveResults LabTest::results() const {
  return analyse_curve(rows_, test_.fit_from, test_.fit_to);
}

double LabTest::tensile_strength() const {
  return test_.kind == Kind::brazilian ? peak_stress_ : 0.0;
}

void LabTest::save(BinaryWriter& out) const {
  out.vector(stage_done_);
  out.value(geometry_);
  out.vector(x0_), out.vector(y0_), out.vector(bottom_band_), out.vector(top_band_),
      out.vector(gauge_);
  out.vector(in_gauge_), out.value(area_per_disk_);
  out.value(start_step_);
  out.vector(rows_);
  out.value(peak_stress_), out.value(peak_row_), out.value(initial_taken_);
  save_optional_model(out, initial_);
  save_optional_model(out, before_peak_);
}

void LabTest::load(BinaryReader& in) {
  in.vector(stage_done_);
  if (stage_done_.size() != stages_.size())
    throw Error("checkpoint: the stage list does not match the config");
  in.value(geometry_);
  in.vector(x0_), in.vector(y0_), in.vector(bottom_band_), in.vector(top_band_), in.vector(gauge_);
  in.vector(in_gauge_), in.value(area_per_disk_);
  in.value(start_step_);
  in.vector(rows_);
  in.value(peak_stress_), in.value(peak_row_), in.value(initial_taken_);
  load_optional_model(in, initial_);
  load_optional_model(in, before_peak_);
}

}  // namespace demdfn
