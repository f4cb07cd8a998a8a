#include "study/study_kind.hpp"

#include <fmt/core.h>

#include "core/error.hpp"

namespace demdfn {

namespace {

// The paper preset (docs/studies.md): micro-parameters are not given by Xu et al. (2021);
// these are typical bonded-rock values, the macro properties they give are in the reports.
constexpr const char* kMaterial = R"(
[material]
density = 2650.0

[material.contact]
modulus = 20e9
stiffness_ratio = 2.5
friction = 0.5

[material.bond]
modulus = 20e9
stiffness_ratio = 2.5
tensile_strength = 20e6
cohesion = 40e6

[material.joint]
friction = 0.5

[solver]
damping = 0.7
steps = 400000

[[stage]]
name = "initial"
at = "initial"
)";

constexpr const char* kPeakStage = R"(
[[stage]]
name = "peak"
at = "peak"
)";

std::string ratio_list(const std::vector<double>& ratios) {
  std::string text;
  for (double r : ratios) text += fmt::format("{}{:.2f}", text.empty() ? "" : ", ", r);
  return "[" + text + "]";
}

std::vector<double> sweep_ratios(bool quick) {
  if (quick) return {0.5, 0.8, 1.1, 1.4};
  std::vector<double> r;
  for (int k = 5; k <= 16; ++k) r.push_back(0.1 * k);
  return r;
}

}  // namespace

const char* name_of(StudyKind kind) {
  switch (kind) {
    case StudyKind::single_crack:
      return "single-crack";
    case StudyKind::double_crack:
      return "double-crack";
    case StudyKind::case_1:
      return "case-1";
    case StudyKind::case_2:
      return "case-2";
  }
  return "?";
}

std::optional<StudyKind> study_kind_from_name(std::string_view name) {
  for (StudyKind k : paper_studies())
    if (name == name_of(k)) return k;
  return std::nullopt;
}

std::vector<StudyKind> paper_studies() {
  return {StudyKind::single_crack, StudyKind::double_crack, StudyKind::case_1, StudyKind::case_2};
}

std::vector<double> preset_map_ratios(StudyKind kind, bool quick) {
  switch (kind) {
    case StudyKind::single_crack:
    case StudyKind::double_crack:
      return quick ? std::vector<double>{0.8} : std::vector<double>{0.6, 1.0, 1.5};
    // The four sizes of the paper's Figures 12 and 14.
    case StudyKind::case_1:
      return quick ? std::vector<double>{0.8, 1.4} : std::vector<double>{1.5, 1.2, 0.9, 0.8};
    case StudyKind::case_2:
      return quick ? std::vector<double>{0.5, 1.1} : std::vector<double>{1.2, 0.9, 0.7, 0.6};
  }
  return {};
}

std::string study_preset(StudyKind kind, bool quick) {
  std::string sample, test;
  switch (kind) {
    case StudyKind::single_crack:
    case StudyKind::double_crack:
      // The paper's 100 mm square sample pulled by grips (quick: 50 mm).
      sample = fmt::format("[sample]\nshape = \"rectangle\"\nwidth = {0}\nheight = {0}\n",
                           quick ? 0.05 : 0.1);
      test = "[test]\ntype = \"tension\"\nstrain_rate = 0.5\npost_peak_fraction = 0.7\n";
      break;
    case StudyKind::case_1:
      // The height follows the image's aspect ratio (set per model).
      sample = "[sample]\nshape = \"rectangle\"\nwidth = 0.1\nheight = 0.1\n";
      test = "[test]\ntype = \"compression\"\nstrain_rate = 0.5\npost_peak_fraction = 0.8\n";
      break;
    case StudyKind::case_2:
      // The paper loads at 0.015/s; 0.2/s keeps the platen forces balanced within a few per
      // cent before the peak (the reports give the quasi-static check) at 1/75 of the cost.
      sample = "[sample]\nshape = \"disc\"\ndiameter = 0.1\n";
      test =
          fmt::format("[test]\ntype = \"brazilian\"\nstrain_rate = {}\npost_peak_fraction = 0.7\n",
                      quick ? 0.5 : 0.2);
      break;
  }
  std::string text =
      fmt::format("# demdfn study {}: preset{}\n", name_of(kind), quick ? " (quick)" : "");
  // R = 0.5 mm as in the paper; the quick case studies use 1 mm disks (a quarter as many).
  const bool coarse = quick && (kind == StudyKind::case_1 || kind == StudyKind::case_2);
  const std::string packing =
      fmt::format("\n[packing]\ntype = \"hexagonal\"\nradius = {}\n", coarse ? "1.0e-3" : "0.5e-3");
  // The quick case studies stop early (their measurement is the initial stage): loading a
  // fractured sample to its peak is the slow part, and the quick variant is a fast check.
  if (coarse) test += "max_strain = 2e-4\n";
  text += sample + "\n" + test + packing + kMaterial + (coarse ? "" : kPeakStage);
  text += fmt::format("\n[measure]\nwindow_ratios = {}\nmap_ratios = {}\n",
                      ratio_list(sweep_ratios(quick)), ratio_list(preset_map_ratios(kind, quick)));
  // Crossed and bent traces: skeleton branches joined through junctions, not components.
  if (kind == StudyKind::case_1 || kind == StudyKind::case_2) text += "extraction = \"skeleton\"\n";
  return text;
}

}  // namespace demdfn
