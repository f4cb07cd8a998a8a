// Spec files of `demdfn dfn generate`: an optional [domain] table (rectangle = [x0, y0, x1, y1]
// or circle = [cx, cy, r]) and one or more [[dfn]] entries, read by the descriptors of run
// configurations (dfn_sections.hpp), so that an entry means the same in both.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/config_value.hpp"
#include "dfn/dfn_spec.hpp"
#include "dfn/fracture.hpp"

namespace demdfn {

struct DfnSpecFile {
  std::string source;
  std::optional<Domain> domain;
  std::vector<DfnSpec> entries;
};

// One entry given as TOML text whose top level holds the entry's keys (kind = ...).
DfnSpec parse_dfn_spec_string(std::string_view toml_text, const std::string& source);
// A whole spec file: optional [domain] and [[dfn]] entries (at least one).
DfnSpecFile parse_dfn_spec_document(std::string_view toml_text, const std::string& source);
// The same from a document tree made from other data (a binding's dict).
DfnSpecFile dfn_spec_document(const ConfigValue& root, const std::string& source);
DfnSpecFile parse_dfn_spec_file(const std::string& path);
// A [domain] table on its own (exactly one of rectangle = [x0, y0, x1, y1] or
// circle = [cx, cy, r], finite numbers, a non-empty shape): the one statement of that rule,
// also read by the command line's --domain / --domain-circle. Throws ConfigError (key
// "domain" or "domain.rectangle" / "domain.circle").
Domain dfn_spec_domain(const ConfigValue& table, const std::string& source);

}  // namespace demdfn
