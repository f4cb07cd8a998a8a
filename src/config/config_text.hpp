// Writing a configuration as TOML text by hand rather than through toml++, so that the file
// keeps the schema's order and carries each key's unit as a comment. Floats are written in
// their shortest form that reads back to the same double, so the round trip is exact.
#pragma once
#include <string>
#include <string_view>

#include "config/config_value.hpp"

namespace demdfn {

// A value as TOML: "text" (escaped), 12, 1.5, true, [1.0, 2.0], { a = 1, b = "x" }.
std::string toml_text(const ConfigValue& value);
std::string toml_string(std::string_view text);

class ConfigText {
 public:
  void header(std::string_view line) {
    text_ += '\n';
    text_ += line;
    text_ += '\n';
  }
  void comment(std::string_view line) {
    text_ += "# ";
    text_ += line;
    text_ += '\n';
  }
  // `name = value`, the note as a comment aligned after it.
  void key(std::string_view name, const ConfigValue& value, std::string_view note = {});
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

}  // namespace demdfn
