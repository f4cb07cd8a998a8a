// Outputs of a laboratory test: the stress-strain table and the summary entries.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "lab/lab_test.hpp"

namespace demdfn {

// stress_strain.csv: step,time,axial_strain,gauge_axial_strain,gauge_lateral_strain,
// axial_stress,gauge_axial_stress,force_top,force_bottom,broken_tension,broken_shear
// (docs/outputs.md).
void write_curve_csv(const std::filesystem::path& path, const std::vector<CurveRow>& rows);

// stress_strain.png: platen and gauge stress against strain, peak and modulus fit range marked.
void write_curve_png(const std::filesystem::path& path, const LabTest& lab);

// cracks.png: the sample's disks (joint particles in a second colour), the fractures of the
// DFN and the crack events (tensile and shear) at their positions.
void write_cracks_png(const std::filesystem::path& path, const Model& model,
                      const std::vector<std::vector<Vec2>>& fractures);

// The "test" object of summary.json.
nlohmann::json test_summary(const LabTest& lab);

}  // namespace demdfn
