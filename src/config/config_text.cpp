#include "config/config_text.hpp"

#include <fmt/format.h>

namespace demdfn {

std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (u < 0x20 || u == 0x7f) {
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(u));
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string toml_text(const ConfigValue& v) {
  switch (v.type) {
    case ConfigValue::Type::boolean:
      return v.boolean ? "true" : "false";
    case ConfigValue::Type::integer:
      return fmt::format("{}", v.integer);
    case ConfigValue::Type::number:
      return float_text(v.number);
    case ConfigValue::Type::string:
      return toml_string(v.string);
    case ConfigValue::Type::array: {
      std::string text;
      for (const ConfigValue& item : v.items) text += (text.empty() ? "" : ", ") + toml_text(item);
      return "[" + text + "]";
    }
    case ConfigValue::Type::table: {
      std::string text;
      for (const auto& [key, item] : v.entries)
        text += fmt::format("{}{} = {}", text.empty() ? "" : ", ", key, toml_text(item));
      return text.empty() ? "{}" : "{ " + text + " }";
    }
    case ConfigValue::Type::other:
      break;
  }
  return "\"?\"";
}

void ConfigText::key(std::string_view name, const ConfigValue& value, std::string_view note) {
  std::string line = fmt::format("{} = {}", name, toml_text(value));
  if (!note.empty()) line = fmt::format("{:<36} # {}", line, note);
  text_ += line + "\n";
}

}  // namespace demdfn
