// Layered configurations: a base TOML document with partial documents merged over it, as
// `demdfn study` builds each model's config from its preset, the user's --config file, the
// --set values and the model's own keys. Merging is by key: tables merge recursively, any
// other value (numbers, strings, arrays, arrays of tables such as [[stage]]) replaces the
// base's. The result is TOML text for parse_config, which validates it.
#pragma once
#include <string>
#include <vector>

namespace demdfn {

struct TomlLayer {
  std::string text;
  std::string source;  // named in syntax errors: "SOURCE:LINE:COL: invalid TOML: ..."
};

// Merges the layers in order (later layers win). Throws demdfn::Error for a syntax error.
std::string merge_toml_layers(const std::vector<TomlLayer>& layers);

// "key.path=value" (a --set option) as a one-line TOML layer; the value is TOML (a number,
// "a string", true, [1, 2]). Throws demdfn::Error naming the option when it is malformed.
TomlLayer toml_assignment_layer(const std::string& assignment);

// True when the document (already valid TOML) has the top-level key.
bool toml_has_key(const std::string& text, const std::string& key);

}  // namespace demdfn
