// Line plots: stress-strain curves, error versus window size, crossplots. Series of (x, y)
// drawn as lines, markers or both, with reference lines, annotated points, a legend and
// labelled axes, written as PNG.
#pragma once
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/overlay.hpp"
#include "plot/palette.hpp"

namespace demdfn::plot {

enum class LineStyle { line, dashed, markers, line_and_markers };

struct Series {
  std::string name{};            // legend text; empty: no legend entry
  std::vector<double> x{}, y{};  // NaN in either breaks the line
  int color = -1;                // palette index; -1: the series' position in the plot
  LineStyle style = LineStyle::line;
  Marker marker = Marker::circle;
  double width = 2.0;        // line width, pixels of a 1200 x 800 figure
  double marker_size = 8.0;  // marker height, same units
};

// A shaded band between two curves lo(x) <= hi(x) (a spread around a series), drawn under
// the series; NaN breaks it.
struct Band {
  std::vector<double> x{}, lo{}, hi{};
  int color = 0;  // palette index
  double alpha = 0.18;
};

// A horizontal or vertical line across the plot at a value, with an optional label.
struct ReferenceLine {
  double value = 0.0;
  std::string label{};
  Rgb color = colors::reference;
  bool dashed = true;
};

// A marked point with a text label, e.g. the chosen window on an error curve.
struct Annotation {
  double x = 0.0, y = 0.0;
  std::string text{};
  Rgb color = colors::black;
  Marker marker = Marker::diamond;
  double marker_size = 13.0;
};

struct LinePlot {
  std::string title{};
  Axis x_axis, y_axis;
  std::vector<Series> series{};
  std::vector<Band> bands{};
  std::vector<ReferenceLine> vertical_lines{}, horizontal_lines{};
  std::vector<Annotation> annotations{};
  LegendPlace legend = LegendPlace::best;
  bool grid = true;

  // Appends a series and returns it for further settings.
  Series& add(std::string name, std::vector<double> x, std::vector<double> y,
              LineStyle style = LineStyle::line);
  void add_band(std::vector<double> x, std::vector<double> lo, std::vector<double> hi, int color) {
    bands.push_back({std::move(x), std::move(lo), std::move(hi), color});
  }
  void add_vertical_line(double x, std::string label = {}) {
    vertical_lines.push_back({x, std::move(label)});
  }
  void add_horizontal_line(double y, std::string label = {}) {
    horizontal_lines.push_back({y, std::move(label)});
  }
  void annotate(double x, double y, std::string text) {
    annotations.push_back({x, y, std::move(text)});
  }

  // Where the physical point (x, y) lands in a width x height picture (the same layout as
  // save_png).
  Pixel pixel_of(double x, double y, int width, int height) const;

  // Writes the figure; throws demdfn::Error naming the path when it cannot be written, or when
  // a series or band has lists of different lengths.
  void save_png(const std::string& path, int width = 1200, int height = 800) const;
};

}  // namespace demdfn::plot
