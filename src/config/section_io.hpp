// The algorithms every section shares, driven by its descriptors (descriptor.hpp): reading a
// table into a struct, checking a struct's keys against their domains, writing a struct as
// TOML and describing a section for the docs and bindings.
#pragma once
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "config/config_text.hpp"
#include "config/descriptor.hpp"
#include "config/key_checker.hpp"
#include "config/key_reader.hpp"

namespace demdfn {

// Reads the table of `reader` into `s` (keys absent from the table keep their values in `s`).
template <class S>
void read_section(const Section<S>& section, const KeyReader& reader, S& s) {
  KeyReader r = reader;
  const ConfigValue* table = r.table();
  std::vector<std::string> given, known;
  for (const Key<S>& key : section.keys) {
    if (!key.applies_to(s)) continue;
    known.push_back(key.name);
    const ConfigValue* value = table != nullptr ? table->find(key.name) : nullptr;
    if (value == nullptr) {
      if (key.required && table != nullptr) r.missing(key.name, key.required_what);
      continue;
    }
    r.record(key.name, *value);
    key.read(s, *value, r);
    given.push_back(key.name);
  }
  known.insert(known.end(), section.subtables.begin(), section.subtables.end());
  r.reject_unknown(known, [&](std::string_view name) -> std::string {
    for (const Key<S>& key : section.keys)
      if (key.name == name && !key.applies_to(s))
        return fmt::format("applies to {} only", key.applies_doc);
    return section.unknown_hint ? section.unknown_hint(name, s) : std::string();
  });
  if (section.finish && table != nullptr) section.finish(s, given, r);
}

// Checks every key of `s` that has a value against its domain; `path` is the struct's full
// key ("material.bond", "wall[1]").
template <class S>
void check_section(const Section<S>& section, const S& s, const std::string& path,
                   const KeyChecker& c) {
  for (const Key<S>& key : section.keys) {
    if (!key.applies_to(s)) continue;
    const std::optional<ConfigValue> value = key.get(s);
    if (!value) continue;
    c.check_value(key.name, path, key.type, key.domain, key.min_integer, key.max_integer,
                  key.min_integer_what, key.message_what(), *value);
  }
  if (section.check_nested) section.check_nested(s, path, c);
}

// Writes `s`: the keys that apply, with their notes; an absent optional key as a comment.
template <class S>
void write_section(const Section<S>& section, const S& s, ConfigText& w) {
  for (const Key<S>& key : section.keys) {
    if (!key.applies_to(s)) continue;
    const std::optional<ConfigValue> value = key.get(s);
    if (value) {
      w.key(key.name, *value, key.note);
    } else if (!key.absent.empty() && !key.absent_comment.empty()) {
      w.comment(key.absent_comment);
    }
  }
}

template <class S>
SectionInfo describe_section(const Section<S>& section, const S& defaults = S{}) {
  SectionInfo info{section.path, section.array, section.title, section.doc, {}};
  for (const Key<S>& key : section.keys) {
    KeyInfo k;
    k.name = key.name;
    k.type = key.type;
    k.unit = key.unit;
    k.doc = key.doc;
    k.absent = key.absent;
    k.applies = key.applies_doc;
    k.required = key.required;
    k.choices = key.choices;
    k.default_doc = key.default_doc;
    if (key.max_integer) {
      k.rule = fmt::format("in [{}, {}]", key.min_integer.value_or(0), *key.max_integer);
    } else if (key.min_integer) {
      k.rule = fmt::format(">= {}", *key.min_integer);
    } else if (key.type == KeyType::number || key.type == KeyType::numbers ||
               key.type == KeyType::point) {
      k.rule = key.domain.text();
    }
    if (!key.required)
      if (const std::optional<ConfigValue> v = key.get(defaults)) k.default_text = toml_text(*v);
    info.keys.push_back(std::move(k));
  }
  return info;
}

}  // namespace demdfn
