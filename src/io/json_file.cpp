#include "io/json_file.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace demdfn {

void write_json(const std::filesystem::path& path, const nlohmann::json& value) {
  std::string text;
  try {
    text = value.dump(2);
  } catch (const nlohmann::json::exception& ex) {
    throw Error(fmt::format("cannot write '{}': {}", path.string(), ex.what()));
  }
  text += '\n';
  write_text_file(path, text);
}

}  // namespace demdfn
