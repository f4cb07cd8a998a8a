// Colour maps (value -> colour) and the colour scale of a figure (map, range, label).
// Tables have 256 entries; a value is mapped to the nearest entry.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "plot/palette.hpp"

namespace demdfn::plot {

enum class ColorMap {
  viridis,         // perceptually uniform, lightness rising monotonically: the default
  turbo,           // rainbow-like but smooth (Google's Turbo): for many distinct levels
  blue_white_red,  // diverging (ColorBrewer RdBu, reversed): signed quantities around 0
};

std::string_view to_string(ColorMap map);

// The 256-entry table of a map, entry 0 for the low end.
const std::array<Rgb, 256>& colormap_table(ColorMap map);

// Colour of t in [0, 1] (clamped; NaN gives the low end).
Rgb map_color(ColorMap map, double t);

// CIE L* lightness (0 black .. 100 white) of an sRGB colour.
double lightness(Rgb c);

// How a figure turns values into colours, and how its colour bar is labelled.
struct ColorScale {
  std::string label{};  // colour bar label, e.g. "coordination number"
  ColorMap map = ColorMap::viridis;
  std::optional<double> min{}, max{};  // fixed ends; unset: from the finite data
  bool symmetric = false;              // auto range made symmetric about 0 (diverging maps)
  double scale = 1.0;                  // tick numbers on the bar show value * scale
};

// The (min, max) the scale uses for these values: fixed ends where set, the finite data range
// otherwise; a degenerate range is widened so that min < max. Without finite data: (0, 1).
std::pair<double, double> color_range(const ColorScale& scale, const std::vector<double>& values);

}  // namespace demdfn::plot
