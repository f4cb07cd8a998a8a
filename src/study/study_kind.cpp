#include "study/study_kind.hpp"

#include "core/error.hpp"

namespace demdfn {

namespace {

std::vector<double> sweep_ratios(bool quick) {
  if (quick) return {0.5, 0.8, 1.1, 1.4};
  std::vector<double> r;
  for (int k = 5; k <= 16; ++k) r.push_back(k / 10.0);
  return r;
}

// The paper preset (docs/studies.md): micro-parameters are not given by Xu et al. (2021);
// these are typical bonded-rock values, the macro properties they give are in the reports.
void set_paper_material(Config& c) {
  c.material.density = 2650.0;
  c.material.contact.stiffness = {20e9, 2.5, std::nullopt, std::nullopt};
  c.material.contact.friction = 0.5;
  c.material.bond.stiffness = {20e9, 2.5, std::nullopt, std::nullopt};
  c.material.bond.tensile_strength = 20e6;
  c.material.bond.cohesion = 40e6;
  c.material.joint.friction = 0.5;
  c.solver.damping = 0.7;
  c.solver.steps = 400000;
}

StageParams stage(const char* name, StageParams::Kind at) {
  StageParams s;
  s.name = name;
  s.kind = at;
  return s;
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

Config study_preset(StudyKind kind, bool quick) {
  Config c;
  switch (kind) {
    case StudyKind::single_crack:
    case StudyKind::double_crack:
      // The paper's 100 mm square sample pulled by grips (quick: 50 mm).
      c.sample.shape = SampleParams::Shape::rectangle;
      c.sample.width = c.sample.height = quick ? 0.05 : 0.1;
      c.test.kind = TestParams::Kind::tension;
      c.test.strain_rate = 0.5;
      c.test.post_peak_fraction = 0.7;
      break;
    case StudyKind::case_1:
      // The height follows the image's aspect ratio (set per model).
      c.sample.shape = SampleParams::Shape::rectangle;
      c.sample.width = c.sample.height = 0.1;
      c.test.kind = TestParams::Kind::compression;
      c.test.strain_rate = 0.5;
      c.test.post_peak_fraction = 0.8;
      break;
    case StudyKind::case_2:
      // The paper loads at 0.015/s; 0.2/s keeps the platen forces balanced within a few per
      // cent before the peak (the reports give the quasi-static check) at 1/75 of the cost.
      c.sample.shape = SampleParams::Shape::disc;
      c.sample.diameter = 0.1;
      c.test.kind = TestParams::Kind::brazilian;
      c.test.strain_rate = quick ? 0.5 : 0.2;
      c.test.post_peak_fraction = 0.7;
      break;
  }
  // R = 0.5 mm as in the paper; the quick case studies use 1 mm disks (a quarter as many).
  const bool coarse = quick && (kind == StudyKind::case_1 || kind == StudyKind::case_2);
  c.packing.kind = PackingParams::Kind::hexagonal;
  c.packing.radius = coarse ? 1.0e-3 : 0.5e-3;
  // The quick case studies stop early (their measurement is the initial stage): loading a
  // fractured sample to its peak is the slow part, and the quick variant is a fast check.
  if (coarse) c.test.max_strain = 2e-4;
  set_paper_material(c);
  c.stages = {stage("initial", StageParams::Kind::initial)};
  if (!coarse) c.stages.push_back(stage("peak", StageParams::Kind::peak));
  c.measure.window_ratios = sweep_ratios(quick);
  c.measure.map_ratios = preset_map_ratios(kind, quick);
  // Crossed and bent traces: skeleton branches joined through junctions, not components.
  if (kind == StudyKind::case_1 || kind == StudyKind::case_2)
    c.measure.extraction = MeasureParams::Extraction::skeleton;
  return c;
}

}  // namespace demdfn
