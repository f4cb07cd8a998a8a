// The descriptors of a [[dfn]] entry (dfn_sections.cpp), shared by run configurations and the
// spec files of `demdfn dfn generate` (dfn_spec_file.hpp).
#pragma once
#include <string>
#include <vector>

#include "config/descriptor.hpp"
#include "config/key_reader.hpp"
#include "dfn/dfn_spec.hpp"

namespace demdfn {

const Section<DfnSpec>& dfn_entry_section();
// The tables nested in an entry, for the docs: dfn.length, dfn.orientation, dfn.sets.
std::vector<SectionInfo> dfn_nested_schema();

// A path as written in a configuration (relative to its file's folder), made absolute so that
// the resolved config works from any folder.
std::string config_path(const std::string& path, const std::string& source);

// One entry from the table of `reader` (its path names the entry: "dfn[0]").
DfnSpec read_dfn_entry(const KeyReader& reader);

}  // namespace demdfn
