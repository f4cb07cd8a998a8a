#include "plot/palette.hpp"

#include <array>

namespace demdfn::plot {

namespace {
// Okabe & Ito (2008), "Color Universal Design"; the order favours contrast on white.
constexpr std::array<Rgb, palette_size> kOkabeIto = {
    rgb_hex(0x0072B2), rgb_hex(0xD55E00), rgb_hex(0x009E73), rgb_hex(0xE69F00),
    rgb_hex(0xCC79A7), rgb_hex(0x56B4E9), rgb_hex(0x000000), rgb_hex(0xF0E442)};
}  // namespace

Rgb palette_color(int index) {
  int i = index % palette_size;
  if (i < 0) i += palette_size;
  return kOkabeIto[static_cast<std::size_t>(i)];
}

}  // namespace demdfn::plot
