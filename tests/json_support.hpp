// Reading the JSON files a run or a study writes, in tests.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace demdfn::testing {

inline nlohmann::json read_json(const std::filesystem::path& path) {
  return nlohmann::json::parse(read_file(path));
}

}  // namespace demdfn::testing
