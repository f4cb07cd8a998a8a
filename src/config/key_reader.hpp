// Reading one table of a configuration tree with located messages: typed conversions of its
// values (the one place of the type rules and their messages), the positions of every key
// read (so that the validator can name them), and the errors of a table.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_error.hpp"
#include "config/config_value.hpp"
#include "core/vec2.hpp"

namespace demdfn {

// Where a key was written: the file (a configuration may be read from several layers) and
// the position of its value (or a table's header).
struct KeyLocation {
  std::string source;
  ValuePosition at;
};
// Full key ("material.bond.cohesion", "wall[1].p2", or a table: "wall[1]") -> where.
using KeyLocations = std::map<std::string, KeyLocation, std::less<>>;

class KeyReader {
 public:
  // `table` may be null (an absent table: nothing to read). `path` is the table's full key.
  KeyReader(std::string source, KeyLocations* locations, const ConfigValue* table,
            std::string path);

  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  const ConfigValue* table() const { return table_; }
  std::string full(std::string_view key) const;
  KeyLocations* locations() const { return locations_; }
  // A reader of a table nested in this one (or of an array element: path "dfn[0]").
  KeyReader nested(const ConfigValue* table, std::string path) const;
  // Records where a key's value was written.
  void record(std::string_view key, const ConfigValue& value) const;

  // Conversions; each fails at the value with the rule broken.
  double number(const ConfigValue& v, std::string_view key) const;  // finite float or integer
  std::uint64_t count(const ConfigValue& v, std::string_view key) const;
  std::int32_t int32(const ConfigValue& v, std::string_view key) const;
  std::int64_t integer(const ConfigValue& v, std::string_view key) const;
  bool boolean(const ConfigValue& v, std::string_view key) const;
  std::string string(const ConfigValue& v, std::string_view key) const;
  Vec2 point(const ConfigValue& v, std::string_view key) const;  // [x, y]
  std::vector<double> numbers(const ConfigValue& v, std::string_view key) const;
  // Exactly `count` numbers, described as `shape` ("[x0, y0, x1, y1]") in the message.
  std::vector<double> numbers(const ConfigValue& v, std::string_view key, std::size_t count,
                              std::string_view shape) const;
  // The index of the value's name in `names`.
  std::size_t choice(const ConfigValue& v, std::string_view key,
                     const std::vector<std::string>& names) const;

  [[noreturn]] void fail(const ConfigValue& v, std::string_view key, std::string_view rule) const;
  // At this table's header (or the document), naming `key` (empty: the table itself).
  [[noreturn]] void fail_table(std::string_view key, std::string_view rule) const;
  // At the key's value when the table holds it, else at the table.
  [[noreturn]] void fail_key(std::string_view key, std::string_view rule) const;
  // "missing required key (what)" at the table.
  [[noreturn]] void missing(std::string_view key, std::string_view what) const;
  // Fails for the first entry of the table not in `known`: "unknown key (did you mean 'x'?);
  // valid keys in [path]: ...", or the hint when it gives one.
  void reject_unknown(const std::vector<std::string>& known,
                      const std::function<std::string(std::string_view)>& hint = {}) const;

 private:
  std::string source_;
  KeyLocations* locations_;
  const ConfigValue* table_;
  std::string path_;
};

// The closest of `valid` to `key` when it is close enough to be a likely typo.
std::optional<std::string> closest_key(std::string_view key, const std::vector<std::string>& valid);

}  // namespace demdfn
