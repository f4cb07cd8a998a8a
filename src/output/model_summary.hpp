// The JSON summary of a model state: counts, clock, energies, boundary forces and crack
// totals (docs/outputs.md lists every key). Keys carry their SI unit as a suffix
// (_s, _m, _j, _n, _m_s) where they have one.
#pragma once
#include <nlohmann/json.hpp>

#include "io/json_file.hpp"

namespace demdfn {

class Model;

nlohmann::json model_summary(const Model& model);

}  // namespace demdfn
