#include "output/measure_params.hpp"

namespace demdfn {

std::string_view name_of(MeasureParams::Extraction extraction) {
  return extraction == MeasureParams::Extraction::skeleton ? "skeleton" : "components";
}

std::string_view name_of(MeasureParams::Layout layout) {
  return layout == MeasureParams::Layout::hexagonal ? "hexagonal" : "square";
}

std::string_view name_of(MeasureParams::LengthEstimator estimator) {
  switch (estimator) {
    case MeasureParams::LengthEstimator::deficit_profile:
      return "deficit-profile";
    case MeasureParams::LengthEstimator::extent:
      return "extent";
    case MeasureParams::LengthEstimator::centres:
      return "centres";
  }
  return "?";
}

}  // namespace demdfn
