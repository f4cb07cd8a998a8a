// A configuration document as a tree of located values, whatever it was read from: the TOML
// reader (toml_reader.hpp) makes one from a file, a binding may make one from its own data.
// The descriptors (descriptor.hpp) read typed configurations from it and write them back to
// it, so parsing, validation and writing never see the file format.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace demdfn {

// Where a value (or a key) was written; line 0: unknown (a value made in code).
struct ValuePosition {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

struct ConfigValue {
  enum class Type { boolean, integer, number, string, array, table, other };
  using Entry = std::pair<std::string, ConfigValue>;

  Type type = Type::table;
  bool boolean = false;
  std::int64_t integer = 0;
  double number = 0.0;
  std::string string;
  std::vector<ConfigValue> items;  // array elements
  std::vector<Entry> entries;      // table entries, in document order
  ValuePosition at;                // the value, or a table's header
  ValuePosition key_at;            // the key it was written under (table entries)

  static ConfigValue of(bool v);
  static ConfigValue of(std::int64_t v);
  static ConfigValue of(double v);
  static ConfigValue of(std::string v);
  static ConfigValue array(std::vector<ConfigValue> items = {});
  static ConfigValue table();

  bool is_number() const { return type == Type::integer || type == Type::number; }
  bool is_table() const { return type == Type::table; }
  bool is_array() const { return type == Type::array; }
  // An array whose elements are all tables ([[key]] blocks); an empty array is one too.
  bool is_array_of_tables() const;
  double as_double() const { return type == Type::integer ? static_cast<double>(integer) : number; }

  // Table access.
  const ConfigValue* find(std::string_view key) const;
  ConfigValue* find(std::string_view key);
  bool contains(std::string_view key) const { return find(key) != nullptr; }
  // Sets `key` (replacing a value already there, or appending).
  ConfigValue& set(std::string key, ConfigValue value);
  // The sub-table at `key`, made (empty) when absent.
  ConfigValue& table_at(std::string key);
};

// The value as a message shows it: "\"text\"", 12, 1.5, true, "an array of 3 element(s)",
// "a table".
std::string describe(const ConfigValue& value);

// A float as TOML writes it: the shortest text that reads back to the same double, with a
// decimal point or an exponent so that it is told apart from an integer; nan, inf, -inf.
std::string float_text(double v);

}  // namespace demdfn
