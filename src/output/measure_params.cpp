#include "output/measure_params.hpp"

namespace demdfn {

std::string_view name_of(MeasureParams::Extraction extraction) {
  return extraction == MeasureParams::Extraction::skeleton ? "skeleton" : "components";
}

}  // namespace demdfn
