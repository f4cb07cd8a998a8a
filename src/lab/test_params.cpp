#include "lab/test_params.hpp"

namespace demdfn {

std::string_view name_of(TestParams::Kind kind) {
  switch (kind) {
    case TestParams::Kind::none:
      return "none";
    case TestParams::Kind::tension:
      return "tension";
    case TestParams::Kind::compression:
      return "compression";
    case TestParams::Kind::brazilian:
      return "brazilian";
  }
  return "?";
}

std::string_view name_of(StageParams::Kind kind) {
  switch (kind) {
    case StageParams::Kind::initial:
      return "initial";
    case StageParams::Kind::strain:
      return "strain";
    case StageParams::Kind::pre_peak:
      return "pre_peak";
    case StageParams::Kind::peak:
      return "peak";
    case StageParams::Kind::post_peak:
      return "post_peak";
    case StageParams::Kind::end:
      return "end";
  }
  return "?";
}

}  // namespace demdfn
