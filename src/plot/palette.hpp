// Colours of the figure library: the RGB triple, the line palette (Okabe–Ito, readable by
// people with the common colour-vision deficiencies) and the few fixed greys the figures use.
#pragma once
#include <cstdint>

namespace demdfn::plot {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// 0xRRGGBB -> Rgb.
constexpr Rgb rgb_hex(std::uint32_t hex) {
  return {static_cast<std::uint8_t>((hex >> 16) & 0xff),
          static_cast<std::uint8_t>((hex >> 8) & 0xff), static_cast<std::uint8_t>(hex & 0xff)};
}

// Number of distinct colours before palette_color cycles.
inline constexpr int palette_size = 8;

// The index-th colour of the line palette, cycling; negative indices are taken modulo too.
// Order: blue, vermillion, bluish green, orange, reddish purple, sky blue, black, yellow (the
// yellow comes last because it has the least contrast on white).
Rgb palette_color(int index);

// Colours with a fixed meaning.
namespace colors {
inline constexpr Rgb white{255, 255, 255};
inline constexpr Rgb black{0, 0, 0};
inline constexpr Rgb text{26, 26, 26};          // all text and the axis frame
inline constexpr Rgb grid{229, 229, 229};       // grid lines of line plots
inline constexpr Rgb reference{110, 110, 110};  // reference lines
inline constexpr Rgb no_data{217, 217, 217};    // NaN cells of a field map
inline constexpr Rgb hatch{150, 150, 150};      // hatch strokes of NaN cells
inline constexpr Rgb disk{168, 187, 204};       // disks drawn without a value or category
inline constexpr Rgb red{213, 94, 0};           // Okabe–Ito vermillion
inline constexpr Rgb blue{0, 114, 178};         // Okabe–Ito blue
}  // namespace colors

}  // namespace demdfn::plot
