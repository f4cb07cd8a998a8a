// Internal to src/plot: sizes that scale with the picture (Style), the layout of the plot
// area with its ticks, labels and title (Frame), and the drawing of those axes. Every figure
// type lays itself out through layout_frame, so pixel_of and save_png agree by construction.
#pragma once
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "plot/axes.hpp"
#include "plot/detail/canvas.hpp"

namespace demdfn::plot::detail {

// Fonts and spacings for one picture size; lengths in pixels.
struct Style {
  double unit = 1.0;  // 1 for a 1200 x 800 picture; all sizes scale with it
  Font tick, label, title, legend;
  double pad = 16, gap = 8, tick_len = 6, frame_width = 1;
  static Style for_size(int width, int height);
  double px(double reference) const { return reference * unit; }
};

// One laid-out axis, in display units (physical value * Axis::scale).
struct AxisTicks {
  double lo = 0, hi = 1;
  Ticks ticks;
  std::vector<std::string> labels;
};

struct FrameRequest {
  std::string title, x_label, y_label;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // physical units
  double x_scale = 1, y_scale = 1;                // display = physical * scale
  bool x_log = false, y_log = false;              // display = log10(physical * scale)
  bool y_reversed = false;                        // y grows downwards
  bool equal_aspect = false;                      // one physical unit = same pixels on x and y
  double right_reserve = 0;   // pixels right of the plot area (colour bar, outside legend)
  double bottom_reserve = 0;  // pixels below the x axis label (legend below)
};

struct Frame {
  int width = 0, height = 0;
  Style style;
  Rect plot;  // the data area
  AxisTicks x, y;
  double x_scale = 1, y_scale = 1;
  bool x_log = false, y_log = false, y_reversed = false;
  double y_label_width = 0;  // widest y tick label
  double below_axis = 0;     // y of the lowest axis text (tick labels or axis label)

  Pixel display_to_pixel(double xd, double yd) const {
    const double fy = y_reversed ? (yd - y.lo) / (y.hi - y.lo) : (y.hi - yd) / (y.hi - y.lo);
    return {plot.x0 + (xd - x.lo) / (x.hi - x.lo) * plot.w(), plot.y0 + fy * plot.h()};
  }
  // Display value of a physical one (NaN for a non-positive value on a log axis).
  double x_display(double x_phys) const { return display(x_phys * x_scale, x_log); }
  double y_display(double y_phys) const { return display(y_phys * y_scale, y_log); }
  Pixel to_pixel(double x_phys, double y_phys) const {
    return display_to_pixel(x_display(x_phys), y_display(y_phys));
  }
  static double display(double v, bool log) {
    return !log ? v : (v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN());
  }
  // Pixels per physical unit along x.
  double x_pixels_per_unit() const { return plot.w() / (x.hi - x.lo) * x_scale; }
};

// Throws demdfn::Error when the picture is too small or too large to lay out.
Frame layout_frame(const FrameRequest& request, int width, int height);

// Light grid lines at the ticks, under the data.
void draw_grid(Canvas& canvas, const Frame& frame);
// Frame border, ticks, tick labels, axis labels and title, over the data.
void draw_axes(Canvas& canvas, const Frame& frame, const FrameRequest& request);

// The largest font not above `font` (down to 60 %) whose text fits in max_width.
Font fit_font(const std::string& text, Font font, double max_width);

}  // namespace demdfn::plot::detail
