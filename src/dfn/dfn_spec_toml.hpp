// Internal: the TOML entry point of the [[dfn]] parser, for the run-configuration parser.
// Kept out of dfn_spec.hpp so that toml++ stays a private dependency of the library.
#pragma once
#include <toml++/toml.h>

#include <string>

#include "dfn/dfn_spec.hpp"

namespace demdfn {

// Parses one [[dfn]] table; `source` is the file it came from (relative paths of kind =
// "file" are resolved against its folder). Throws demdfn::Error "FILE: line L, column C:
// [[dfn]] key: rule" for unknown keys, wrong types and bad values.
DfnSpec parse_dfn_spec(const toml::table& entry, const std::string& source);

// Parses a [domain] table (rectangle = [x0, y0, x1, y1] or circle = [cx, cy, r]).
Domain parse_domain_table(const toml::table& table, const std::string& source);

}  // namespace demdfn
