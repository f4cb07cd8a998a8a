// TOML run configuration -> typed Config, in two passes over the descriptors
// (config_schema.hpp): reading checks structure (known tables and keys, types, names, array
// lengths) and records where each key was written; the validator then checks every key's
// domain and the rules between keys (config_rules.hpp) on the typed Config, naming the position
// reading recorded. Because validate_config runs the same validator, a Config built in code
// obeys exactly the rules of one read from a file, and each rule is written once.
#include "config/config_parser.hpp"

#include "config/config_rules.hpp"
#include "config/config_schema.hpp"
#include "config/toml_reader.hpp"

namespace demdfn {

void apply_config_layer(Config& config, const ConfigValue& layer, const std::string& source,
                        KeyLocations* locations) {
  const KeyReader root(source, locations, &layer, "");
  for (const ConfigSection& section : config_sections()) section.read(config, root);
  root.reject_unknown(config_tables());
}

void validate_config(const Config& config, const KeyChecker& checker) {
  for (const ConfigSection& section : config_sections()) section.check(config, checker);
  check_config_rules(checker, config);
}

void validate_config(const Config& config, const std::string& source_name) {
  validate_config(config, KeyChecker(source_name, nullptr));
}

Config parse_config(std::string_view toml_text, const std::string& source_name) {
  return config_from_tree(read_toml(toml_text, source_name), source_name);
}

Config config_from_tree(const ConfigValue& root, const std::string& source_name) {
  Config config;
  config.source = source_name;
  KeyLocations locations;
  apply_config_layer(config, root, source_name, &locations);
  validate_config(config, KeyChecker(source_name, &locations));
  return config;
}

Config load_config_file(const std::string& path) {
  return parse_config(read_config_text(path), path);
}

}  // namespace demdfn
