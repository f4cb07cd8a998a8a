// Outputs of a laboratory test: the stress-strain table and the summary entries.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "lab/lab_test.hpp"

namespace demdfn {

// stress_strain.csv: step,time,axial_strain,gauge_axial_strain,gauge_lateral_strain,
// axial_stress,gauge_axial_stress,force_top,force_bottom,broken_tension,broken_shear (docs/outputs.md).
void write_curve_csv(const std::filesystem::path& path, const std::vector<CurveRow>& rows);

// The "test" object of summary.json.
nlohmann::json test_summary(const LabTest& lab);

}  // namespace demdfn
