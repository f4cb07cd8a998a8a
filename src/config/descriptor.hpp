// Descriptors of configuration keys: for each key of a section, its name, type, unit, domain,
// documentation and how it reaches the member of the stage's parameter struct. One table per
// section (config_sections.cpp) drives everything that handles keys:
//   the parser     reads each key a table holds (type errors at the value, unknown keys named
//                  with the valid ones), then the section's own rules between keys;
//   the validator  checks every key's domain on a typed struct however it was made (a file,
//                  code, a binding), then the rules between keys and sections;
//   the writer     writes every key with its value and a comment (the resolved config);
//   the docs       docs/config.md is generated from the tables (config_docs.hpp);
//   bindings       walk the tables at run time (config_schema()) to convert their own data.
// A key is described once; its default is the member's default in its parameter struct.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_value.hpp"

namespace demdfn {

// The values a number may take.
struct NumberDomain {
  enum class Kind { finite, positive, non_negative, at_least, range };
  Kind kind = Kind::finite;
  double lo = 0.0, hi = 0.0;
  bool open_low = false;     // range: lo < v (else lo <= v)
  bool closed_high = false;  // range: v <= hi (else v < hi)

  static NumberDomain finite() { return {}; }
  static NumberDomain positive() { return {Kind::positive}; }
  static NumberDomain non_negative() { return {Kind::non_negative}; }
  static NumberDomain at_least(double lo) { return {Kind::at_least, lo}; }
  // [lo, hi), (lo, hi], ... as the flags say.
  static NumberDomain range(double lo, double hi, bool open_low, bool closed_high) {
    return {Kind::range, lo, hi, open_low, closed_high};
  }

  bool holds(double v) const;
  // "expected a positive number (m)", with `what` the unit or meaning of the value.
  std::string expected(std::string_view what) const;
  // The rule as the docs write it: "> 0", ">= 0", ">= 1", "in [0, 1)"; "" for finite.
  std::string text() const;
};

// How a key is written and checked; the docs name it in the Type column.
enum class KeyType {
  number,   // a float or an integer, finite
  count,    // an integer >= 0 (counts, steps, seeds), at most 2^63 - 1
  int32,    // a 32-bit signed integer
  integer,  // any TOML integer (its range is checked by the stage that uses it)
  boolean,
  string,
  choice,   // one of a list of names
  point,    // [x, y]
  numbers,  // an array of numbers
  table,    // a sub-table read by its own descriptors (or a number in its place: see doc)
  tables,   // an array of sub-tables ([[key]])
};
std::string_view to_string(KeyType type);

class KeyReader;
class KeyChecker;

// One key of a section whose values live in a struct S.
template <class S>
struct Key {
  std::string name;
  KeyType type = KeyType::number;
  std::string unit;  // docs' Unit column ("" for none)
  std::string what;  // what the value is, in messages (default: the unit)
  std::string doc;   // docs' Rule column, after the domain
  std::string note;  // comment after the key in the resolved config
  // An optional key: absent means something; this says what (docs' Default column, and a
  // comment in the resolved config).
  std::string absent;
  std::string absent_comment;  // the resolved config's comment for an absent value ("": none)
  std::string default_doc;     // docs' Default column when the default is not a plain value
  NumberDomain domain;         // numbers, points and arrays of numbers (each element)
  std::optional<std::int64_t> min_integer;  // counts and int32: the smallest value
  std::optional<std::int64_t> max_integer;  // counts and int32: the largest value
  std::string min_integer_what;             // its meaning in messages
  bool required = false;  // a missing key is an error (required_what says what it is)
  std::string required_what;
  std::vector<std::string> choices;       // choice: the valid names
  std::function<bool(const S&)> applies;  // absent: the key applies to every entry
  std::string applies_doc;                // when it applies, for the docs

  // Reads the value (already found in the table) into the struct; type errors are the
  // reader's (KeyReader::fail).
  std::function<void(S&, const ConfigValue&, KeyReader&)> read;
  // The member as a value; nullopt when an optional member is absent.
  std::function<std::optional<ConfigValue>(const S&)> get;

  const std::string& message_what() const { return what.empty() ? unit : what; }
  bool applies_to(const S& s) const { return !applies || applies(s); }
};

// A section: a table ([name]) or an array of tables ([[name]]) of structs S.
template <class S>
struct Section {
  std::string path;     // "material.bond", "wall", "dfn"
  bool array = false;   // [[path]] blocks
  std::string title{};  // docs: after the heading, e.g. "(linear parallel bonds)"
  std::string doc{};    // docs: prose under the heading (markdown)
  std::vector<Key<S>> keys{};
  std::vector<std::string> subtables{};  // sections nested in this table ("contact", ...)
  // Before reading entry `index` of an array (defaults that depend on the index).
  std::function<void(S&, std::size_t index)> init{};
  // After reading a table: the rules between its keys that reading enforces, with the keys
  // the table held.
  std::function<void(S&, const std::vector<std::string>& given, KeyReader&)> finish{};
  // Hints for keys of the table that no descriptor names ("write join = false").
  std::function<std::string(std::string_view key, const S&)> unknown_hint{};
  // The domains of the tables nested in an entry (read by its keys with their own sections:
  // a [[dfn]] entry's length, orientation and sets), checked after its own keys by the
  // validator; `path` is the entry's full key ("dfn[0]").
  std::function<void(const S&, const std::string& path, const KeyChecker&)> check_nested{};
};

// What the docs and bindings see of a key and a section, without the struct type.
struct KeyInfo {
  std::string name;
  KeyType type = KeyType::number;
  std::string unit, doc, absent, applies;
  std::string rule;          // the domain as text ("> 0"), "" for none
  std::string default_text;  // as the resolved config writes it; "" when absent or required
  std::string default_doc;   // the Default column when the default is not a plain value
  bool required = false;
  std::vector<std::string> choices;
};

struct SectionInfo {
  std::string path;
  bool array = false;
  std::string title, doc;
  std::vector<KeyInfo> keys;
};

// The whole schema of a run configuration, in file order (config_sections.cpp).
const std::vector<SectionInfo>& config_schema();

}  // namespace demdfn
