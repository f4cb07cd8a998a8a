// The sections of a run configuration in file order, each driven by its descriptor table
// (config_sections.cpp): the parser, the validator, the writer and the docs walk this list, so
// a section is added in one place.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/config_text.hpp"
#include "config/descriptor.hpp"
#include "config/key_checker.hpp"
#include "config/key_reader.hpp"

namespace demdfn {

struct ConfigSection {
  SectionInfo info;
  // Reads the section's table(s) under the document's root into the config; a section the
  // document does not hold keeps its values (a layer over a base config).
  std::function<void(Config&, const KeyReader& root)> read;
  std::function<void(const Config&, ConfigText&)> write;
  // The domain of every key that has a value.
  std::function<void(const Config&, const KeyChecker&)> check;
};

const std::vector<ConfigSection>& config_sections();

// The top-level tables, in file order ("sample", "packing", ..., "dfn").
const std::vector<std::string>& config_tables();

}  // namespace demdfn
