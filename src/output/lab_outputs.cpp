#include "output/lab_outputs.hpp"

#include <fmt/core.h>

#include "io/csv_writer.hpp"
#include "plot/line_plot.hpp"
#include "plot/scene.hpp"

namespace demdfn {

namespace fs = std::filesystem;

void write_curve_csv(const fs::path& path, const std::vector<CurveRow>& rows) {
  CsvWriter csv(path, {"step", "time", "axial_strain", "gauge_axial_strain", "gauge_lateral_strain",
                       "axial_stress", "gauge_axial_stress", "force_top", "force_bottom",
                       "broken_tension", "broken_shear"});
  for (const CurveRow& r : rows)
    csv.row(r.step, r.time, r.axial_strain, r.gauge_axial_strain, r.gauge_lateral_strain,
            r.axial_stress, r.gauge_axial_stress, r.force_top, r.force_bottom, r.broken_tension,
            r.broken_shear);
  csv.close();
}

nlohmann::json test_summary(const LabTest& lab) {
  const CurveResults r = lab.results();
  const LabGeometry& g = lab.geometry();
  return {{"type", std::string(name_of(lab.config().kind))},
          {"platen_speed_m_s", g.platen_speed},
          {"gauge_length_m", g.gauge_length},
          {"width_m", g.width},
          {"rows", lab.curve().size()},
          {"has_peak", r.has_peak},
          {"peak_reached", r.peak_reached},
          {"poisson_ratio_valid", r.poisson_valid},
          {"poisson_ratio_note", r.poisson_note},
          {"peak_step", r.peak_step},
          {"youngs_modulus_platens_pa", r.youngs_modulus_platens},
          {"modulus_fit_points", r.fit_points},
          {"modulus_fit_range", {lab.config().fit_from, lab.config().fit_to}},
          {"max_force_mismatch_before_peak", r.max_force_mismatch}};
}

void write_curve_png(const std::filesystem::path& path, const LabTest& lab) {
  const auto& rows = lab.curve();
  if (rows.size() < 2) return;
  const bool brazilian = lab.config().kind == TestParams::Kind::brazilian;
  plot::LinePlot p;
  p.title = fmt::format("{} test: stress-strain curve", name_of(lab.config().kind));
  p.x_axis = {"axial strain (%)", 100.0};
  p.y_axis = {brazilian ? "indirect tensile stress 2F/(pi D t) (MPa)" : "axial stress (MPa)", 1e-6};
  std::vector<double> strain, stress, gauge_strain, gauge_stress;
  for (const CurveRow& r : rows) {
    strain.push_back(r.axial_strain);
    stress.push_back(r.axial_stress);
    gauge_strain.push_back(r.gauge_axial_strain);
    gauge_stress.push_back(r.gauge_axial_stress);
  }
  p.add("platens (force / area vs platen strain)", strain, stress);
  if (!brazilian)
    p.add("gauge region (Love stress vs gauge strain)", gauge_strain, gauge_stress,
          plot::LineStyle::dashed);
  const CurveResults res = lab.results();
  if (res.has_peak) {
    p.annotate(res.strain_at_peak, res.peak_stress,
               fmt::format("peak {:.3g} MPa", res.peak_stress * 1e-6));
    p.add_horizontal_line(lab.config().fit_from * res.peak_stress, "modulus fit range");
    p.add_horizontal_line(lab.config().fit_to * res.peak_stress, "");
  }
  p.save_png(path.string(), 1200, 800);
}

void write_cracks_png(const std::filesystem::path& path, const Model& model,
                      const std::vector<std::vector<Vec2>>& fractures) {
  const auto& P = model.particles;
  plot::SceneImage scene;
  scene.title = fmt::format("sample with {} crack events", model.cracks.size());
  scene.x_axis = {"x (mm)", 1000.0, {}, {}, 0.02};
  scene.y_axis = {"y (mm)", 1000.0, {}, {}, 0.02};
  scene.disks.x.assign(P.x.begin(), P.x.end());
  scene.disks.y.assign(P.y.begin(), P.y.end());
  scene.disks.r.assign(P.radius.begin(), P.radius.end());
  for (std::size_t p = 0; p < P.size(); ++p)
    scene.disks.category.push_back(P.type[p] == ParticleType::joint ? 1 : 0);
  scene.disks.category_names = {"disk (type I)", "joint disk (type II)"};
  scene.disks.category_colors = {plot::colors::disk, plot::Rgb{240, 228, 66}};
  for (const auto& f : fractures) {
    plot::Polyline line;
    for (const Vec2& q : f) {
      line.x.push_back(q.x);
      line.y.push_back(q.y);
    }
    line.color = plot::colors::black;
    line.width = 2.0;
    line.name = scene.overlays.polylines.empty() ? "fracture (DFN)" : "";
    scene.overlays.polylines.push_back(std::move(line));
  }
  plot::MarkerSet tension, shear;
  tension.name = "tensile crack";
  tension.color = plot::colors::red;
  tension.marker = plot::Marker::circle;
  tension.size = 6.0;
  shear.name = "shear crack";
  shear.color = plot::colors::blue;
  shear.marker = plot::Marker::square;
  shear.size = 6.0;
  for (const CrackEvent& c : model.cracks) {
    plot::MarkerSet& set = c.mode == BondState::broken_shear ? shear : tension;
    set.x.push_back(c.x);
    set.y.push_back(c.y);
  }
  scene.overlays.markers = {tension, shear};
  scene.save_png(path.string(), 1200, 1100);
}

}  // namespace demdfn
