#include "plot/panels.hpp"

#include "plot/detail/canvas.hpp"

namespace demdfn::plot {

void save_side_by_side(const std::vector<std::string>& pictures, const std::string& path) {
  detail::save_png_row(pictures, path, 24);
}

}  // namespace demdfn::plot
