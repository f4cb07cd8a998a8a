// A study's figures (PNG, under figures/), from its results at one measurement stage:
//   crack studies  error_<arrangement>_dip<θ>.png: crack length error versus R_w/2R, one
//                  curve per crack length (the paper's Figures 7 and 10), with the paper's
//                  reported error level; optimal_<arrangement>.png: optimal R_w/2R versus
//                  L/2R, one series per dip angle (Figures 8 and 11), with the paper's range;
//   case studies   error_<case>.png: the error curve of the case's DFN, and the coordination
//                  maps of the chosen window sizes copied next to it (Figures 12 and 14).
// Returns the written files relative to the study folder, in reading order.
#pragma once
#include <string>
#include <vector>

#include "study/study_results.hpp"

namespace demdfn {

struct StudyFigure {
  std::string file;  // relative to the study folder
  std::string caption;
};

std::vector<StudyFigure> write_study_figures(const StudyPlan& plan,
                                             const std::vector<ModelResult>& results,
                                             std::size_t stage);

}  // namespace demdfn
