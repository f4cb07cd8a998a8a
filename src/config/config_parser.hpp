// Reading a run configuration: TOML text -> typed, validated Config (config.hpp). Every error
// is a ConfigError whose message names the file, the line and column, the full key and the
// rule broken, e.g.
//   hex.toml:12:11: material.density: expected a positive number (kg/m^3), got -3
// The schema (keys, types, units, defaults, rules) is generated into docs/config.md from the
// descriptors (config_sections.cpp).
#pragma once
#include <string>
#include <string_view>

#include "config/config.hpp"
#include "config/config_value.hpp"
#include "config/key_checker.hpp"
#include "config/key_reader.hpp"

namespace demdfn {

// Reads and parses a file; a file that cannot be read gives an error naming it
// (read_config_text, toml_reader.hpp).
Config load_config_file(const std::string& path);

// Parses TOML text; `source_name` is used in messages and stored in Config::source.
// Absent keys get their defaults; the result has passed validate_config.
Config parse_config(std::string_view toml_text, const std::string& source_name);

// A configuration tree read over the defaults and validated, as parse_config reads a file's:
// for trees made from other data (a binding's dict); positions are those the tree holds.
Config config_from_tree(const ConfigValue& root, const std::string& source_name);

// Reads a configuration tree over `config`: the keys it holds replace the config's, an array of
// tables ([[stage]]) replaces the config's whole list, everything else is kept. Checks types
// and unknown keys (not the values: validate the result), recording where each key was written
// in `locations` when given.
void apply_config_layer(Config& config, const ConfigValue& layer, const std::string& source,
                        KeyLocations* locations = nullptr);

// Checks every key's domain and every rule between keys on a Config however it was built.
// Without the source positions the messages name the source and the key but no line.
void validate_config(const Config& config, const std::string& source_name);
void validate_config(const Config& config, const KeyChecker& checker);

}  // namespace demdfn
