// Writing the resolved run configuration: every key with its value, defaults filled in, as
// TOML that parse_config reads back into an equal Config. Each run stores it in its output
// folder so that the run can be repeated exactly.
#pragma once
#include <string>
#include <string_view>

#include "config/config.hpp"

namespace demdfn {

std::string to_toml(const Config& config);

}  // namespace demdfn
