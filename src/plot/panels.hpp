// Figures side by side in one picture, e.g. an input map in its own orientation beside the
// model made from it.
#pragma once
#include <string>
#include <vector>

namespace demdfn::plot {

// Writes the PNG files `pictures` in a row (tops aligned, white gaps) to `path`; throws
// demdfn::Error naming a picture that cannot be read or the path that cannot be written.
void save_side_by_side(const std::vector<std::string>& pictures, const std::string& path);

}  // namespace demdfn::plot
