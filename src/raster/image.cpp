#include "raster/image.hpp"

namespace demdfn {

std::size_t Image8::count_nonzero() const {
  std::size_t n = 0;
  for (std::uint8_t v : pixels) n += v != 0;
  return n;
}

}  // namespace demdfn
