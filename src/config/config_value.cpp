#include "config/config_value.hpp"

#include <fmt/format.h>

#include <cmath>

namespace demdfn {

ConfigValue ConfigValue::of(bool v) {
  ConfigValue c;
  c.type = Type::boolean;
  c.boolean = v;
  return c;
}

ConfigValue ConfigValue::of(std::int64_t v) {
  ConfigValue c;
  c.type = Type::integer;
  c.integer = v;
  return c;
}

ConfigValue ConfigValue::of(double v) {
  ConfigValue c;
  c.type = Type::number;
  c.number = v;
  return c;
}

ConfigValue ConfigValue::of(std::string v) {
  ConfigValue c;
  c.type = Type::string;
  c.string = std::move(v);
  return c;
}

ConfigValue ConfigValue::array(std::vector<ConfigValue> items) {
  ConfigValue c;
  c.type = Type::array;
  c.items = std::move(items);
  return c;
}

ConfigValue ConfigValue::table() {
  return ConfigValue{};
}

bool ConfigValue::is_array_of_tables() const {
  if (type != Type::array) return false;
  for (const ConfigValue& item : items)
    if (!item.is_table()) return false;
  return true;
}

const ConfigValue* ConfigValue::find(std::string_view key) const {
  for (const Entry& e : entries)
    if (e.first == key) return &e.second;
  return nullptr;
}

ConfigValue* ConfigValue::find(std::string_view key) {
  for (Entry& e : entries)
    if (e.first == key) return &e.second;
  return nullptr;
}

ConfigValue& ConfigValue::set(std::string key, ConfigValue value) {
  if (ConfigValue* existing = find(key)) return *existing = std::move(value);
  entries.emplace_back(std::move(key), std::move(value));
  return entries.back().second;
}

ConfigValue& ConfigValue::table_at(std::string key) {
  if (ConfigValue* existing = find(key)) return *existing;
  return set(std::move(key), table());
}

std::string float_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);  // shortest round-trip form
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string describe(const ConfigValue& value) {
  switch (value.type) {
    case ConfigValue::Type::string:
      return fmt::format("\"{}\"", value.string);
    case ConfigValue::Type::integer:
      return fmt::format("{}", value.integer);
    case ConfigValue::Type::number:
      return float_text(value.number);
    case ConfigValue::Type::boolean:
      return value.boolean ? "true" : "false";
    case ConfigValue::Type::array:
      return fmt::format("an array of {} element(s)", value.items.size());
    case ConfigValue::Type::table:
      return "a table";
    case ConfigValue::Type::other:
      break;
  }
  return "a date/time";
}

}  // namespace demdfn
