// The rules of a run configuration between keys and between sections (config_rules.cpp).
#pragma once
#include <vector>

#include "config/config.hpp"
#include "config/key_checker.hpp"

namespace demdfn {

void check_config_rules(const KeyChecker& checker, const Config& config);
// The rules of [[dfn]] entries alone (a spec file of `dfn generate`).
void check_dfn_entries(const KeyChecker& checker, const std::vector<DfnSpec>& entries);

}  // namespace demdfn
