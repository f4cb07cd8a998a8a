#include "lab/lab_outputs.hpp"

#include "io/config_writer.hpp"
#include "io/csv_writer.hpp"

namespace demdfn {

namespace fs = std::filesystem;

void write_curve_csv(const fs::path& path, const std::vector<CurveRow>& rows) {
  CsvWriter csv(path, {"step", "time", "axial_strain", "gauge_axial_strain", "gauge_lateral_strain",
                       "axial_stress", "gauge_axial_stress", "force_top", "force_bottom", "broken_tension", "broken_shear"});
  for (const CurveRow& r : rows)
    csv.row(r.step, r.time, r.axial_strain, r.gauge_axial_strain, r.gauge_lateral_strain, r.axial_stress,
            r.gauge_axial_stress, r.force_top, r.force_bottom, r.broken_tension, r.broken_shear);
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
          {"peak_step", r.peak_step},
          {"youngs_modulus_platens_pa", r.youngs_modulus_platens},
          {"modulus_fit_points", r.fit_points},
          {"modulus_fit_range", {lab.config().fit_from, lab.config().fit_to}},
          {"max_force_mismatch_before_peak", r.max_force_mismatch}};
}

}  // namespace demdfn
