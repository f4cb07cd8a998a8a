// "Did you mean ...?": the valid name closest to a mistyped one (config keys, commands).
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace demdfn {

// Levenshtein distance, ignoring ASCII case.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest of `valid`, when it is close enough to be a likely typo (at most 2 edits, or
// a third of the name's length).
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& valid);

}  // namespace demdfn
