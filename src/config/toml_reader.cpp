#include "config/toml_reader.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/config_error.hpp"
#include "core/error.hpp"

namespace demdfn {
namespace {

ValuePosition position_of(const toml::source_region& region) {
  return {region.begin.line, region.begin.column};
}

ConfigValue convert(const toml::node& node) {
  ConfigValue v;
  v.at = position_of(node.source());
  switch (node.type()) {
    case toml::node_type::string:
      v.type = ConfigValue::Type::string;
      v.string = node.as_string()->get();
      break;
    case toml::node_type::integer:
      v.type = ConfigValue::Type::integer;
      v.integer = node.as_integer()->get();
      break;
    case toml::node_type::floating_point:
      v.type = ConfigValue::Type::number;
      v.number = node.as_floating_point()->get();
      break;
    case toml::node_type::boolean:
      v.type = ConfigValue::Type::boolean;
      v.boolean = node.as_boolean()->get();
      break;
    case toml::node_type::array:
      v.type = ConfigValue::Type::array;
      for (const toml::node& item : *node.as_array()) v.items.push_back(convert(item));
      break;
    case toml::node_type::table:
      v.type = ConfigValue::Type::table;
      for (auto&& [key, child] : *node.as_table()) {
        ConfigValue c = convert(child);
        c.key_at = position_of(key.source());
        if (c.key_at.line == 0) c.key_at = c.at;
        v.entries.emplace_back(std::string(key.str()), std::move(c));
      }
      break;
    default:
      v.type = ConfigValue::Type::other;
  }
  return v;
}

}  // namespace

ConfigValue read_toml(std::string_view text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    fail_config(source, position_of(e.source()), "",
                fmt::format("invalid TOML: {}", e.description()));
  }
  ConfigValue tree = convert(root);
  return tree;
}

std::string read_config_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(fmt::format("{}: is a directory, not a config file", path));
  if (!std::filesystem::exists(path, ec))
    throw Error(fmt::format("{}: no such config file (check the path)", path));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(fmt::format("{}: cannot open the config file for reading (permission?)", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(fmt::format("cannot read config file '{}'", path));
  return text.str();
}

}  // namespace demdfn
