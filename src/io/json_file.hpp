// Writing a JSON document to a file, whole (through a temporary file renamed into place).
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

namespace demdfn {

// Writes `value` pretty-printed (two-space indent, trailing newline) via a temporary file
// renamed into place; throws demdfn::Error naming the file on failure.
void write_json(const std::filesystem::path& path, const nlohmann::json& value);
// The same, flushed to the disk with its folder (io/durable_file.hpp).
void write_json_durably(const std::filesystem::path& path, const nlohmann::json& value);

}  // namespace demdfn
