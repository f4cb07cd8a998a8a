// Ternary diagrams of three proportions, as Sanderson & Nixon (2015) plot fracture networks:
// the I-Y-X node triangle and the I-I / C-I / C-C branch triangle. An equilateral triangle
// with component `a` at the top corner, `b` bottom left and `c` bottom right; grid lines every
// 10 % with labels every 20 %; points (a marker and a label) and reference curves (lines of
// constant connections per branch, say) with their labels.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/overlay.hpp"
#include "plot/palette.hpp"

namespace demdfn::plot {

struct TernaryPoint {
  double a = 0.0, b = 0.0, c = 0.0;  // any non-negative amounts; drawn as proportions
  std::string label{};
  int color = 0;  // palette index
  Marker marker = Marker::circle;
  double size = 16.0;  // pixels of a 1200 x 800 figure
};

struct TernaryCurve {
  std::vector<double> a{}, b{}, c{};  // points of a polyline, as amounts
  std::string label{};                // written at the curve's last point
  Rgb color = colors::reference;
  bool dashed = true;
};

struct TernaryPlot {
  std::string title{};
  std::string subtitle{};
  std::array<std::string, 3> corners{"A", "B", "C"};  // top, bottom left, bottom right
  std::vector<TernaryPoint> points{};
  std::vector<TernaryCurve> curves{};

  // Where the proportions (a, b, c) / (a + b + c) land in a width x height picture.
  Pixel pixel_of(double a, double b, double c, int width, int height) const;

  // Writes the figure; throws demdfn::Error naming the path when it cannot be written, or for
  // a negative amount or a point whose amounts sum to zero.
  void save_png(const std::string& path, int width = 1000, int height = 900) const;
};

}  // namespace demdfn::plot
