// The JSON summary of a model state: counts, clock, energies, boundary forces and crack
// totals (docs/outputs.md lists every key). Keys carry their SI unit as a suffix
// (_s, _m, _j, _n, _m_s) where they have one.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

namespace demdfn {

class Model;

nlohmann::json model_summary(const Model& model);

// Writes `value` pretty-printed (two-space indent, trailing newline) via a temporary file
// renamed into place; throws demdfn::Error naming the file on failure.
void write_json(const std::filesystem::path& path, const nlohmann::json& value);

}  // namespace demdfn
