// Internal to src/plot: legend entries, their layout in a box (a column inside or right of the
// plot, or wrapped rows below it), the choice of the inside corner that covers the fewest data
// points, and the drawing.
#pragma once
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/detail/canvas.hpp"
#include "plot/detail/frame.hpp"

namespace demdfn::plot::detail {

struct LegendEntry {
  enum class Kind { line, marker, line_marker, patch, ring };
  std::string text;
  Kind kind = Kind::line;
  Rgb color = colors::black;
  double width = 2.0;  // line width (already in pixels of this picture)
  bool dashed = false;
  Marker marker = Marker::circle;
  double marker_size = 8.0;  // pixels of this picture
};

struct LegendLayout {
  double w = 0, h = 0;       // box size
  std::vector<Pixel> items;  // top-left of each entry, relative to the box
  double row_height = 0, sample_width = 0;
  bool boxed = true;
};

// Column (rows = entries) unless `in_rows`, which wraps entries into rows of at most max_width.
LegendLayout layout_legend(const std::vector<LegendEntry>& entries, const Style& st, bool in_rows,
                           double max_width);

// Top-left corner of the box for an inside place; `best` tries the corners and edge centres in
// matplotlib's order and takes the one covering the fewest of `samples` (data pixels).
Pixel place_inside(const Frame& frame, const LegendLayout& layout, LegendPlace place,
                   const std::vector<Pixel>& samples);

// True for `best` and the corners: the legend is drawn over the plot area.
bool legend_inside(LegendPlace place);

// Lays the legend out for `place` and reserves its room in the frame request (right of the
// plot beyond what is already reserved there, or below the axis label).
LegendLayout plan_legend(const std::vector<LegendEntry>& entries, LegendPlace place,
                         const Style& st, int width, FrameRequest& request);

// Top-left corner of the legend once the frame is laid out. `right_offset`: pixels right of the
// plot taken by something else (a colour bar); `samples`: data pixels, for inside places.
Pixel legend_origin(const Frame& frame, const LegendLayout& layout, LegendPlace place,
                    double right_offset, const std::vector<Pixel>& samples);

// How many of `samples` lie under the legend box at `origin` (with a small margin).
std::size_t covered_samples(const Frame& frame, const LegendLayout& layout, Pixel origin,
                            const std::vector<Pixel>& samples);

void draw_legend(Canvas& canvas, const std::vector<LegendEntry>& entries, const Style& st,
                 const LegendLayout& layout, Pixel origin);

// Adds points every few pixels along a-b to `out` (for place_inside).
void sample_segment(Pixel a, Pixel b, std::vector<Pixel>& out, double spacing = 4.0);

}  // namespace demdfn::plot::detail
