// The one TOML reader of demdfn (toml++): a document as a located value tree
// (config_value.hpp), and TOML text written from one. Nothing else sees TOML; a syntax error is
// a ConfigError "SOURCE:LINE:COLUMN: invalid TOML: ...".
#pragma once
#include <string>
#include <string_view>

#include "config/config_value.hpp"

namespace demdfn {

// The document's root table; `source` names the text in messages.
ConfigValue read_toml(std::string_view text, const std::string& source);

// The text of a file; otherwise an error naming it: "X: no such config file (check the path)",
// "X: is a directory, not a config file", or that it cannot be opened or read.
std::string read_config_text(const std::string& path);

}  // namespace demdfn
