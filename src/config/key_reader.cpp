#include "config/key_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/closest_name.hpp"

namespace demdfn {

// The "did you mean" of unknown keys: the one rule of core/closest_name.hpp.
std::optional<std::string> closest_key(std::string_view key,
                                       const std::vector<std::string>& valid) {
  return closest_name(key, valid);
}

KeyReader::KeyReader(std::string source, KeyLocations* locations, const ConfigValue* table,
                     std::string path)
    : source_(std::move(source)), locations_(locations), table_(table), path_(std::move(path)) {
  if (table_ != nullptr && !path_.empty() && locations_ != nullptr)
    (*locations_)[path_] = {source_, table_->at};
}

std::string KeyReader::full(std::string_view key) const {
  if (key.empty()) return path_;
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

KeyReader KeyReader::nested(const ConfigValue* table, std::string path) const {
  return KeyReader(source_, locations_, table, std::move(path));
}

void KeyReader::record(std::string_view key, const ConfigValue& value) const {
  if (locations_ != nullptr) (*locations_)[full(key)] = {source_, value.at};
}

void KeyReader::fail(const ConfigValue& v, std::string_view key, std::string_view rule) const {
  fail_config(source_, v.at, full(key), rule);
}

void KeyReader::fail_table(std::string_view key, std::string_view rule) const {
  fail_config(source_, table_ != nullptr ? table_->at : ValuePosition{}, full(key), rule);
}

void KeyReader::fail_key(std::string_view key, std::string_view rule) const {
  if (table_ != nullptr)
    if (const ConfigValue* v = table_->find(key)) fail(*v, key, rule);
  fail_table(key, rule);
}

void KeyReader::missing(std::string_view key, std::string_view what) const {
  fail_table(key, fmt::format("missing required key ({})", what));
}

double KeyReader::number(const ConfigValue& v, std::string_view key) const {
  if (v.type == ConfigValue::Type::integer) return static_cast<double>(v.integer);
  if (v.type == ConfigValue::Type::number) {
    if (!std::isfinite(v.number))
      fail(v, key, fmt::format("expected a finite number, got {}", describe(v)));
    return v.number;
  }
  fail(v, key, fmt::format("expected a number, got {}", describe(v)));
}

std::int64_t KeyReader::integer(const ConfigValue& v, std::string_view key) const {
  if (v.type != ConfigValue::Type::integer)
    fail(v, key, fmt::format("expected an integer, got {}", describe(v)));
  return v.integer;
}

std::uint64_t KeyReader::count(const ConfigValue& v, std::string_view key) const {
  const std::int64_t i = integer(v, key);
  if (i < 0) fail(v, key, fmt::format("expected an integer >= 0, got {}", i));
  return static_cast<std::uint64_t>(i);
}

std::int32_t KeyReader::int32(const ConfigValue& v, std::string_view key) const {
  const std::int64_t i = integer(v, key);
  if (i < std::numeric_limits<std::int32_t>::min() || i > std::numeric_limits<std::int32_t>::max())
    fail(v, key, fmt::format("expected a 32-bit integer, got {}", i));
  return static_cast<std::int32_t>(i);
}

bool KeyReader::boolean(const ConfigValue& v, std::string_view key) const {
  if (v.type != ConfigValue::Type::boolean)
    fail(v, key, fmt::format("expected true or false, got {}", describe(v)));
  return v.boolean;
}

std::string KeyReader::string(const ConfigValue& v, std::string_view key) const {
  if (v.type != ConfigValue::Type::string)
    fail(v, key, fmt::format("expected a string, got {}", describe(v)));
  return v.string;
}

Vec2 KeyReader::point(const ConfigValue& v, std::string_view key) const {
  if (!v.is_array() || v.items.size() != 2)
    fail(v, key, fmt::format("expected an array of 2 numbers [x, y], got {}", describe(v)));
  return {number(v.items[0], key), number(v.items[1], key)};
}

std::vector<double> KeyReader::numbers(const ConfigValue& v, std::string_view key) const {
  if (!v.is_array()) fail(v, key, fmt::format("expected an array of numbers, got {}", describe(v)));
  std::vector<double> out;
  for (const ConfigValue& item : v.items) out.push_back(number(item, key));
  return out;
}

std::vector<double> KeyReader::numbers(const ConfigValue& v, std::string_view key,
                                       std::size_t count, std::string_view shape) const {
  if (!v.is_array() || v.items.size() != count)
    fail(v, key,
         fmt::format("expected an array of {} numbers {}, got {}", count, shape, describe(v)));
  return numbers(v, key);
}

std::size_t KeyReader::choice(const ConfigValue& v, std::string_view key,
                              const std::vector<std::string>& names) const {
  std::string valid;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (v.type == ConfigValue::Type::string && v.string == names[k]) return k;
    valid += fmt::format("{}\"{}\"", valid.empty() ? "" : ", ", names[k]);
  }
  fail(v, key, fmt::format("expected one of {}, got {}", valid, describe(v)));
}

void KeyReader::reject_unknown(const std::vector<std::string>& known,
                               const std::function<std::string(std::string_view)>& hint) const {
  if (table_ == nullptr) return;
  for (const auto& [name, value] : table_->entries) {
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    const bool is_table = value.is_table() ||
                          (value.is_array() && !value.items.empty() && value.is_array_of_tables());
    std::string rule = hint ? hint(name) : std::string();
    if (rule.empty()) {
      rule = is_table ? "unknown table" : "unknown key";
      if (auto suggestion = closest_key(name, known))
        rule += fmt::format(" (did you mean '{}'?)", *suggestion);
      std::string valid;
      for (const std::string& k : known) valid += fmt::format("{}{}", valid.empty() ? "" : ", ", k);
      rule += path_.empty() ? fmt::format("; valid top-level tables: {}", valid)
                            : fmt::format("; valid keys in [{}]: {}", path_, valid);
    }
    ValuePosition at = value.key_at.line != 0 ? value.key_at : value.at;
    fail_config(source_, at, full(name), rule);
  }
}

}  // namespace demdfn
