#include "solver/step_stages.hpp"

namespace demdfn {

const char* name_of(StepStage stage) {
  switch (stage) {
    case StepStage::rebuild:
      return "rebuild";
    case StepStage::bonds:
      return "bonds";
    case StepStage::cracks:
      return "cracks";
    case StepStage::contacts:
      return "contacts";
    case StepStage::walls:
      return "walls";
    case StepStage::gather:
      return "gather";
    case StepStage::grips:
      return "grips";
    case StepStage::motion:
      return "motion";
    case StepStage::boundary:
      return "boundary";
  }
  return "?";
}

double StageTimes::total() const {
  double t = 0.0;
  for (double s : seconds) t += s;
  return t;
}

}  // namespace demdfn
