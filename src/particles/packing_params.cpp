#include "particles/packing_params.hpp"

namespace demdfn {

std::string_view name_of(SampleParams::Shape shape) {
  switch (shape) {
    case SampleParams::Shape::rectangle:
      return "rectangle";
    case SampleParams::Shape::disc:
      return "disc";
  }
  return "?";
}

std::string_view name_of(PackingParams::Kind kind) {
  switch (kind) {
    case PackingParams::Kind::hexagonal:
      return "hexagonal";
    case PackingParams::Kind::square:
      return "square";
    case PackingParams::Kind::polydisperse:
      return "polydisperse";
  }
  return "?";
}

}  // namespace demdfn
