// docs/config.md as generated from the key descriptors (config_docs.cpp); `demdfn docs config`
// prints it and a test compares it with the committed file.
#pragma once
#include <string>

namespace demdfn {

std::string config_reference_markdown();

}  // namespace demdfn
