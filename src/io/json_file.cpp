#include "io/json_file.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "io/durable_file.hpp"

namespace demdfn {

namespace {

std::string json_text(const std::filesystem::path& path, const nlohmann::json& value) {
  try {
    return value.dump(2) + '\n';
  } catch (const nlohmann::json::exception& ex) {
    throw Error(fmt::format("cannot write '{}': {}", path.string(), ex.what()));
  }
}

}  // namespace

void write_json(const std::filesystem::path& path, const nlohmann::json& value) {
  write_text_file(path, json_text(path, value));
}

void write_json_durably(const std::filesystem::path& path, const nlohmann::json& value) {
  write_file_durably(path, json_text(path, value));
}

}  // namespace demdfn
