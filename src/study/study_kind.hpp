// The studies of Xu et al. (2021) that `demdfn study` runs (SPEC section 7), and their presets:
// the paper preset sample, packing and micro-parameters (docs/studies.md), as typed run
// configurations without fractures. A study reads the user's --config file and --set values
// over its preset, then adds each model's fractures (study_plan.hpp).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"

namespace demdfn {

enum class StudyKind { single_crack, double_crack, case_1, case_2 };

const char* name_of(StudyKind kind);  // "single-crack", "double-crack", "case-1", "case-2"
std::optional<StudyKind> study_kind_from_name(std::string_view name);
// The four studies in the order `demdfn study paper` runs them.
std::vector<StudyKind> paper_studies();

// The preset of a study. `quick`: the small variant for a fast end-to-end check (smaller
// crack-study sample, coarser case-study particles, fewer windows).
Config study_preset(StudyKind kind, bool quick);

// Window sizes R_w/2R whose coordination maps a study draws (the sweep uses them all).
std::vector<double> preset_map_ratios(StudyKind kind, bool quick);

}  // namespace demdfn
