#include "bonds/bond_params.hpp"

namespace demdfn {

std::string_view name_of(BondParams::Scatter scatter) {
  switch (scatter) {
    case BondParams::Scatter::none:
      return "none";
    case BondParams::Scatter::weibull:
      return "weibull";
    case BondParams::Scatter::normal:
      return "normal";
  }
  return "?";
}

}  // namespace demdfn
