// Layered configurations, as `demdfn study` builds each model's config: the study's preset (a
// Config made in C++), then the user's --config file, the command line's shortcuts and the --set
// values, each a layer read over the config so far (apply_config_layer: tables merge, a key's
// value replaces the one below, an array of tables such as [[stage]] replaces the whole list).
// Every layer keeps its own source, so an error names the file (or option) and line where the
// key was written.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "config/config.hpp"
#include "config/config_value.hpp"
#include "config/key_reader.hpp"

namespace demdfn {

struct ConfigLayer {
  ConfigValue tree;
  std::string source;

  ConfigLayer() = default;
  // A TOML document; a syntax error is "SOURCE:LINE:COL: invalid TOML: ...".
  ConfigLayer(std::string_view toml_text, std::string source);
  // One typed value at a dotted key (a command-line shortcut): no text to read.
  static ConfigLayer value(std::string_view dotted_key, ConfigValue value, std::string source);

  bool has_table(std::string_view key) const { return tree.contains(key); }
};

// "key.path=value" (a --set option) as a layer; the value is TOML (a number, "a string", true,
// [1, 2]). Throws demdfn::Error naming the option when it is malformed.
ConfigLayer toml_assignment_layer(const std::string& assignment);

// Reads the layers in order over `config` (types and keys checked; validate the result).
void apply_layers(Config& config, const std::vector<ConfigLayer>& layers,
                  KeyLocations* locations = nullptr);

}  // namespace demdfn
