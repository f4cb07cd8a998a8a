// Reading a run configuration: TOML text -> typed, validated Config (io/config.hpp).
// Every error is a demdfn::Error whose message names the file, the line and column, the full
// key and the rule broken, e.g.
//   hex.toml:12:11: material.density: expected a positive number (kg/m^3), got -3
// The schema (keys, types, units, defaults, rules) is documented in docs/config.md.
#pragma once
#include <string>
#include <string_view>

#include "config/config.hpp"

namespace demdfn {

// Reads and parses a file; a file that cannot be read gives "cannot open config file 'X'".
Config load_config_file(const std::string& path);

// Parses TOML text; `source_name` is used in messages and stored in Config::source.
// Absent keys get their defaults; the result has passed validate_config.
Config parse_config(std::string_view toml_text, const std::string& source_name);

// Checks every value rule and cross-field rule on a Config however it was built. Without
// the TOML source the messages name the file and the key but no line.
void validate_config(const Config& config, const std::string& source_name);

}  // namespace demdfn
