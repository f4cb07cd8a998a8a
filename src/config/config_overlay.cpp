#include "config/config_overlay.hpp"

#include <fmt/format.h>

#include "config/config_error.hpp"
#include "config/config_parser.hpp"
#include "config/toml_reader.hpp"

namespace demdfn {

ConfigLayer::ConfigLayer(std::string_view toml_text, std::string source_name)
    : tree(read_toml(toml_text, source_name)), source(std::move(source_name)) {}

ConfigLayer ConfigLayer::value(std::string_view dotted_key, ConfigValue value,
                               std::string source_name) {
  ConfigLayer layer;
  layer.source = std::move(source_name);
  ConfigValue* table = &layer.tree;
  std::string_view rest = dotted_key;
  for (std::size_t dot = rest.find('.'); dot != std::string_view::npos; dot = rest.find('.')) {
    table = &table->table_at(std::string(rest.substr(0, dot)));
    rest.remove_prefix(dot + 1);
  }
  table->set(std::string(rest), std::move(value));
  return layer;
}

ConfigLayer toml_assignment_layer(const std::string& assignment) {
  const std::string source = fmt::format("--set {}", assignment);
  const auto eq = assignment.find('=');
  const auto key = assignment.substr(0, eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || key.find_first_not_of(" \t") == std::string::npos)
    throw Error(
        fmt::format("{}: expected KEY=VALUE, e.g. material.bond.tensile_strength=30e6", source));
  try {
    return ConfigLayer(assignment, source);
  } catch (const ConfigError& e) {
    throw Error(fmt::format(
        "{}: expected KEY=VALUE with a TOML value (a number, \"text\", true, [1, 2]): {}", source,
        e.rule()));
  }
}

void apply_layers(Config& config, const std::vector<ConfigLayer>& layers, KeyLocations* locations) {
  for (const ConfigLayer& layer : layers)
    apply_config_layer(config, layer.tree, layer.source, locations);
}

}  // namespace demdfn
