// Things drawn on top of a field map or a scene, in physical coordinates: lines (true
// fractures, bonds), circle outlines (measurement windows), markers (crack events) and text.
// Widths and sizes are in pixels of a 1200 x 800 figure and grow with the figure. An item with
// a non-empty name gets a legend entry.
#pragma once
#include <string>
#include <vector>

#include "plot/palette.hpp"

namespace demdfn::plot {

enum class Marker { circle, square, triangle, diamond, cross, plus };

// A connected line through (x[k], y[k]); NaN coordinates break it into pieces.
struct Polyline {
  std::vector<double> x{}, y{};
  Rgb color = colors::black;
  double width = 2.5;
  bool dashed = false;
  bool closed = false;
  std::string name{};
};

// Many independent segments (x0, y0) - (x1, y1) of one style, e.g. every bond of a sample.
struct SegmentSet {
  std::vector<double> x0{}, y0{}, x1{}, y1{};
  Rgb color = colors::black;
  double width = 1.0;
  std::string name{};
  void add(double ax, double ay, double bx, double by) {
    x0.push_back(ax);
    y0.push_back(ay);
    x1.push_back(bx);
    y1.push_back(by);
  }
};

// Circle outlines of centre (x[k], y[k]) and radius r[k] (physical units).
struct CircleSet {
  std::vector<double> x{}, y{}, r{};
  Rgb color = colors::black;
  double width = 1.5;
  std::string name{};
};

// Filled markers at (x[k], y[k]) with a thin white edge so that they stand out on any field.
struct MarkerSet {
  std::vector<double> x{}, y{};
  Marker marker = Marker::circle;
  Rgb color = colors::black;
  double size = 8.0;  // marker height in pixels
  std::string name{};
};

// Text anchored at a physical point; `boxed` puts a white, slightly transparent box behind it.
struct TextLabel {
  double x = 0.0, y = 0.0;
  std::string text{};
  Rgb color = colors::text;
  bool boxed = true;
  bool centred = false;  // centre the text on the point; otherwise it starts right of it
};

struct Overlays {
  std::vector<SegmentSet> segments{};
  std::vector<Polyline> polylines{};
  std::vector<CircleSet> circles{};
  std::vector<MarkerSet> markers{};
  std::vector<TextLabel> labels{};

  bool empty() const {
    return segments.empty() && polylines.empty() && circles.empty() && markers.empty() &&
           labels.empty();
  }
};

}  // namespace demdfn::plot
