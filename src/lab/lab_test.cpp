#include "lab/lab_test.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/cell_grid.hpp"
#include "core/error.hpp"
#include "io/binary_stream.hpp"
#include "solver/model_builder.hpp"

namespace demdfn {

namespace {

using Kind = TestParams::Kind;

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

// A grip band: the disks with axial coordinate in [s_lo, s_hi], held along the axis (and
// across it unless lateral_free), as apply_grips holds a band along y.
void add_band_grip(Model& m, const LabGeometry& g, const std::string& name, double s_lo,
                   double s_hi, bool lateral_free) {
  auto& P = m.particles;
  const std::uint8_t axial_fix = g.axis.x == 0.0 ? kFixY : kFixX;
  Grip grip;
  grip.name = name;
  std::size_t members = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (P.fixed[p]) continue;  // a disk belongs to the first band that holds it
    const double s = g.axial_of({P.x[p], P.y[p]});
    if (s < s_lo || s > s_hi) continue;
    P.fixed[p] = lateral_free ? axial_fix : kFixAll;
    P.group[p] = static_cast<std::int32_t>(m.grips.size());
    if (!lateral_free) {
      P.vx[p] = 0.0;
      P.vy[p] = 0.0;
      P.omega[p] = 0.0;
    } else {
      (axial_fix == kFixY ? P.vy[p] : P.vx[p]) = 0.0;
    }
    ++members;
  }
  if (members == 0)
    throw Error(fmt::format("lab test: grip '{}' holds no particle (axial band [{}, {}] m)", name,
                            s_lo, s_hi));
  m.grips.push_back(grip);
}

// The band's disks move at v along the axis (only along it when the band is lateral-free).
void drive_band(Model& m, const std::vector<std::uint32_t>& band, const LabGeometry& g, double v) {
  const Vec2 u = g.along(v);
  for (std::uint32_t p : band) {
    if (m.particles.fixed[p] & kFixX) m.particles.vx[p] = u.x;
    if (m.particles.fixed[p] & kFixY) m.particles.vy[p] = u.y;
  }
}

// Clips a convex polygon to the half-plane (x - o) . e <= t (Sutherland-Hodgman).
std::vector<Vec2> clip(const std::vector<Vec2>& poly, Vec2 o, Vec2 e, double t) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2 a = poly[k], b = poly[(k + 1) % poly.size()];
    const double da = dot(a - o, e) - t, db = dot(b - o, e) - t;
    if (da <= 0.0) out.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
      out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

}  // namespace

Vec2 loading_axis_vector(double degrees) {
  if (degrees == 90.0) return {0.0, 1.0};
  if (degrees == 0.0) return {1.0, 0.0};
  const double a = degrees * std::numbers::pi / 180.0;
  return {std::cos(a), std::sin(a)};
}

RadicalCell radical_cell(const std::vector<Vec2>& c, const std::vector<double>& r, std::size_t k,
                         const std::vector<std::uint32_t>& neighbours, double reach) {
  const Vec2 o = c[k];
  std::vector<Vec2> poly{{o.x - reach, o.y - reach},
                         {o.x + reach, o.y - reach},
                         {o.x + reach, o.y + reach},
                         {o.x - reach, o.y + reach}};
  for (std::uint32_t j : neighbours) {
    if (j == k) continue;
    const Vec2 d = c[j] - o;
    const double dist = norm(d);
    if (!(dist > 0.0)) continue;
    // Points of equal power: (x - o) . e = (d^2 + r_k^2 - r_j^2) / (2 d).
    poly =
        clip(poly, o, (1.0 / dist) * d, (dist * dist + r[k] * r[k] - r[j] * r[j]) / (2.0 * dist));
    if (poly.size() < 3) return {};
  }
  RadicalCell cell;
  for (std::size_t q = 0; q < poly.size(); ++q) {
    const Vec2 a = poly[q], b = poly[(q + 1) % poly.size()];
    cell.area += a.x * b.y - a.y * b.x;
    cell.farthest = std::max(cell.farthest, norm(a - o));
  }
  cell.area = 0.5 * std::abs(cell.area);
  return cell;
}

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
  g.axis = loading_axis_vector(test_.loading_axis_deg);
  if (test_.kind == Kind::tension && test_.grip_lateral_free && g.axis.x != 0.0 && g.axis.y != 0.0)
    throw Error(fmt::format(
        "lab test: lateral-free grips hold the disks along x or y only; loading axis {} deg "
        "needs test.grip_lateral_free = false",
        test_.loading_axis_deg));
  g.q_min = g.s_min = 1e300;
  g.q_max = g.s_max = -1e300;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Vec2 c{P.x[p], P.y[p]};
    g.q_min = std::min(g.q_min, g.lateral_of(c) - P.radius[p]);
    g.q_max = std::max(g.q_max, g.lateral_of(c) + P.radius[p]);
    g.s_min = std::min(g.s_min, g.axial_of(c) - P.radius[p]);
    g.s_max = std::max(g.s_max, g.axial_of(c) + P.radius[p]);
  }
  g.width = g.q_max - g.q_min;
  const double height = g.s_max - g.s_min;
  if (test_.kind == Kind::tension) {
    const double band = test_.grip_thickness * 2.0 * m.mean_radius();
    if (2.0 * band >= height)
      throw Error(fmt::format(
          "lab test: grip bands of {} m each leave no free length in a sample {} m long "
          "(lower test.grip_thickness)",
          band, height));
    add_band_grip(m, g, "bottom", g.s_min - 1.0, g.s_min + band, test_.grip_lateral_free);
    add_band_grip(m, g, "top", g.s_max - band, g.s_max + 1.0, test_.grip_lateral_free);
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
    bottom.p1 = g.point(g.s_min, g.q_min - margin);
    bottom.p2 = g.point(g.s_min, g.q_max + margin);
    top.name = "top_platen";
    top.p1 = g.point(g.s_max, g.q_max + margin);
    top.p2 = g.point(g.s_max, g.q_min - margin);
    bottom.friction = top.friction = test_.platen_friction;
    m.walls = {bottom, top};
    g.gauge_length = height;
  }
  g.platen_speed =
      test_.platen_velocity ? *test_.platen_velocity : 0.5 * test_.strain_rate * g.gauge_length;
  // Central gauge region: the middle half in each direction.
  g.gauge_q0 = g.q_min + 0.25 * g.width;
  g.gauge_q1 = g.q_max - 0.25 * g.width;
  g.gauge_s0 = g.s_min + 0.25 * height;
  g.gauge_s1 = g.s_max - 0.25 * height;
  in_gauge_.assign(P.size(), 0);
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Vec2 c{P.x[p], P.y[p]};
    const double q = g.lateral_of(c), s = g.axial_of(c);
    if (q > g.gauge_q0 && q < g.gauge_q1 && s > g.gauge_s0 && s < g.gauge_s1) {
      gauge_.push_back(static_cast<std::uint32_t>(p));
      in_gauge_[p] = 1;
    }
  }
  keep_closed_gauge_cells(m);
  x0_ = P.x;
  y0_ = P.y;
  start_step_ = m.step_count;
  drive(m);
}

// The area the gauge disks stand for: their radical Voronoi cells among the disks within
// 2 (r + r_max). A disk surrounded by neighbours has its cell's corners within 0.9 (r + r_max)
// of its centre (hexagonal lattice: 1.15 r of 1.8 r; square: 1.41 r); a disk on the edge of the
// packing has a cell open to the outside or reaching past that (a recessed disk of a
// hexagonal edge: 2 r), and leaves the gauge region (the middle of a rectangle loaded at an
// angle reaches its corners).
void LabTest::keep_closed_gauge_cells(const Model& m) {
  const auto& P = m.particles;
  double r_max = 0.0;
  for (double r : P.radius) r_max = std::max(r_max, r);
  CellGrid grid;
  grid.build(P.x, P.y, 4.0 * r_max);
  std::vector<Vec2> centres(P.size());
  for (std::size_t p = 0; p < P.size(); ++p) centres[p] = {P.x[p], P.y[p]};
  const std::vector<double> radii(P.radius.begin(), P.radius.end());
  std::vector<std::uint32_t> near, kept;
  geometry_.gauge_area = 0.0;
  for (std::uint32_t p : gauge_) {
    const double reach = 2.0 * (P.radius[p] + r_max);
    grid.query_disc(P.x, P.y, P.x[p], P.y[p], reach, near);
    const RadicalCell cell = radical_cell(centres, radii, p, near, reach);
    if (!(cell.area > 0.0) || cell.farthest > 0.9 * (P.radius[p] + r_max)) {
      in_gauge_[p] = 0;
      continue;
    }
    geometry_.gauge_area += cell.area;
    kept.push_back(p);
  }
  gauge_ = std::move(kept);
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
  const LabGeometry& g = geometry_;
  if (test_.kind == Kind::tension) {
    const Vec2 down = g.along(-speed), up = g.along(speed);
    m.grips[0].vx = down.x;
    m.grips[0].vy = down.y;
    m.grips[1].vx = up.x;
    m.grips[1].vy = up.y;
    drive_band(m, bottom_band_, g, -speed);
    drive_band(m, top_band_, g, speed);
  } else {
    m.walls[0].velocity = g.along(speed);
    m.walls[1].velocity = g.along(-speed);
  }
}

CurveRow LabTest::measure(const Model& m) const {
  const auto& P = m.particles;
  const LabGeometry& g = geometry_;
  CurveRow row;
  row.step = m.step_count;
  row.time = m.time;
  const double sign = test_.kind == Kind::tension ? 1.0 : -1.0;  // loading sense
  double opening = 0.0;  // increase of the distance between the loading ends
  if (test_.kind == Kind::tension) {
    const std::uint32_t b = bottom_band_.front(), t = top_band_.front();
    opening = (g.axial_of({P.x[t], P.y[t]}) - g.axial_of({x0_[t], y0_[t]})) -
              (g.axial_of({P.x[b], P.y[b]}) - g.axial_of({x0_[b], y0_[b]}));
    // The sample pulls the top band back and the bottom band forward.
    row.force_top = -g.axial_of({m.grips[1].force_x, m.grips[1].force_y});
    row.force_bottom = g.axial_of({m.grips[0].force_x, m.grips[0].force_y});
  } else {
    opening = (g.axial_of(m.walls[1].p1) - g.s_max) - (g.axial_of(m.walls[0].p1) - g.s_min);
    row.force_top = g.axial_of(m.walls[1].force);      // disks push the top platen out
    row.force_bottom = -g.axial_of(m.walls[0].force);  // and the bottom one
  }
  row.axial_strain = sign * opening / g.gauge_length;
  const double force = 0.5 * (row.force_top + row.force_bottom);
  row.axial_stress = test_.kind == Kind::brazilian
                         ? brazilian_tensile_strength(force, g.width, thickness_)
                         : force / (g.width * thickness_);
  std::vector<double> q0, uq, s0, us;
  for (std::uint32_t p : gauge_) {
    const Vec2 ref{x0_[p], y0_[p]}, u{P.x[p] - x0_[p], P.y[p] - y0_[p]};
    q0.push_back(g.lateral_of(ref));
    uq.push_back(g.lateral_of(u));
    s0.push_back(g.axial_of(ref));
    us.push_back(g.axial_of(u));
  }
  row.gauge_axial_strain = sign * fitted_slope(s0, us);
  row.gauge_axial_stress = sign * gauge_axial_stress(m);
  row.gauge_lateral_strain = sign * fitted_slope(q0, uq);
  for (const CrackEvent& c : m.cracks)
    (c.mode == BondState::broken_shear ? row.broken_shear : row.broken_tension)++;
  return row;
}

double LabTest::gauge_axial_stress(const Model& m) const {
  // Love formula over the gauge disks, tension positive: sigma_aa = (1 / (A t)) sum over bonds
  // and touching contacts of w (f . a)(l . a), f the pair force on i, l = x_j - x_i, w one
  // half for each end that is a gauge disk, A the area of the gauge disks' cells. Every disk
  // carries its own share and its own cell, so the result does not depend on where the rows
  // of a lattice fall against the gauge region's edges.
  const auto& P = m.particles;
  const LabGeometry& g = geometry_;
  double sum = 0.0;
  auto add = [&](std::int32_t i, std::int32_t j, const PairForce& f) {
    const int ends =
        in_gauge_[static_cast<std::size_t>(i)] + in_gauge_[static_cast<std::size_t>(j)];
    if (ends == 0) return;
    sum += 0.5 * ends * g.axial_of({f.fx, f.fy}) * g.axial_of({P.x[j] - P.x[i], P.y[j] - P.y[i]});
  };
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.state[k] == BondState::intact) add(m.bonds.i[k], m.bonds.j[k], m.bonds.force[k]);
  for (std::size_t k = 0; k < m.contacts.size(); ++k)
    if (m.contacts.fn[k] > 0.0) add(m.contacts.i[k], m.contacts.j[k], m.contacts.force[k]);
  const double area = g.gauge_area * thickness_;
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
  out.vector(in_gauge_);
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
  in.vector(in_gauge_);
  in.value(start_step_);
  in.vector(rows_);
  in.value(peak_stress_), in.value(peak_row_), in.value(initial_taken_);
  load_optional_model(in, initial_);
  load_optional_model(in, before_peak_);
}

}  // namespace demdfn
