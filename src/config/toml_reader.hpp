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

// The text of a file; "cannot open config file 'X'" (or "...: it is a directory") otherwise.
std::string read_config_text(const std::string& path);

}  // namespace demdfn
