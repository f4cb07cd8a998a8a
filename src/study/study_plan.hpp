// What a study runs: its settings (from the command line), the base configuration and one run
// configuration per model, all typed. The base is the study's preset with the user's --config
// file, the command line's shortcuts and --set values read over it (config/config_overlay.hpp:
// an error names the file or option and line of the key); a model's config is the base with
// the model's fractures ([[dfn]]) and lean output folders. base_config.toml in the study folder
// is the base as resolved config.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/config_overlay.hpp"
#include "dfn/placements.hpp"
#include "study/case_inputs.hpp"
#include "study/study_kind.hpp"

namespace demdfn {

struct StudySettings {
  bool quick = false;
  // Crack studies: lengths (m), dip angles (degrees), double-crack arrangements; empty: preset.
  std::vector<double> lengths;
  std::vector<double> dips;
  std::vector<DoubleArrangement> arrangements;
  std::vector<ConfigLayer> overrides;  // the --config file, shortcuts, each --set, in order
  CaseSource case_1, case_2;
  bool keep_states = false;  // full model folders (state files) instead of lean ones
  // Crack studies: packing realisations per crack configuration (a random packing's seeds
  // packing.seed, +1, ...); their error draws are pooled. 1: one packing.
  std::size_t realisations = 1;
};

// Crack-study defaults: L = 20..50 mm (quick: 15 and 25 mm in the 50 mm sample), dips 0..45
// degrees (quick: 0 and 30), all three arrangements (quick: each once, L = 15 mm, dip 0).
std::vector<double> preset_lengths(StudyKind kind, bool quick);
std::vector<double> preset_dips(StudyKind kind, bool quick);

struct StudyModel {
  std::string name;             // folder under models/, e.g. "single_L30_dip15"
  std::string group;            // the crack configuration: name without the realisation ("_r2")
  std::size_t realisation = 0;  // packing realisation (seed packing.seed + realisation)
  std::string arrangement;      // "single", "distant", "collinear", "stacked", "case-1", "case-2"
  double length = 0.0;          // m (crack studies)
  double dip_deg = 0.0;
  Config config;
  std::filesystem::path folder;
};

struct StudyPlan {
  StudyKind kind = StudyKind::single_crack;
  bool quick = false;
  std::filesystem::path dir;
  Config base;                           // merged preset and overrides, no fractures
  std::vector<std::string> stage_names;  // measurement stages; the first is the primary one
  std::vector<StudyModel> models;
  CaseInput case_input;  // case studies
};

// Writes dir/base_config.toml and (case studies) dir/input/, and returns the plan. Throws
// demdfn::Error for invalid overrides (naming base_config.toml's line and the key) or inputs.
StudyPlan plan_study(StudyKind kind, const StudySettings& settings,
                     const std::filesystem::path& dir);

}  // namespace demdfn
