#include "config/config_overlay.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <sstream>

#include "core/error.hpp"

namespace demdfn {

namespace {

toml::table parse_layer(const TomlLayer& layer) {
  try {
    return toml::parse(layer.text, layer.source);
  } catch (const toml::parse_error& e) {
    const auto& at = e.source().begin;
    throw Error(fmt::format("{}:{}:{}: invalid TOML: {}", layer.source, at.line, at.column,
                            e.description()));
  }
}

void merge_into(toml::table& base, const toml::table& overlay) {
  for (const auto& [key, value] : overlay) {
    toml::node* existing = base.get(key);
    if (existing != nullptr && existing->is_table() && value.is_table()) {
      merge_into(*existing->as_table(), *value.as_table());
    } else {
      base.insert_or_assign(key, value);
    }
  }
}

}  // namespace

std::string merge_toml_layers(const std::vector<TomlLayer>& layers) {
  toml::table merged;
  for (const TomlLayer& layer : layers) merge_into(merged, parse_layer(layer));
  std::ostringstream out;
  out << toml::toml_formatter(merged);
  return out.str() + "\n";
}

TomlLayer toml_assignment_layer(const std::string& assignment) {
  const std::string source = fmt::format("--set {}", assignment);
  const auto eq = assignment.find('=');
  const auto key = assignment.substr(0, eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || key.find_first_not_of(" \t") == std::string::npos)
    throw Error(
        fmt::format("{}: expected KEY=VALUE, e.g. material.bond.tensile_strength=30e6", source));
  TomlLayer layer{assignment, source};
  try {
    (void)toml::parse(layer.text, source);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format(
        "{}: expected KEY=VALUE with a TOML value (a number, \"text\", true, [1, 2]): {}", source,
        e.description()));
  }
  return layer;
}

bool toml_has_key(const std::string& text, const std::string& key) {
  return parse_layer({text, "config"}).contains(key);
}

}  // namespace demdfn
