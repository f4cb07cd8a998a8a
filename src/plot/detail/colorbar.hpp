// Internal to src/plot: the colour bar right of a map or scene (gradient, ticks, tick labels,
// vertical label, and a "no data" swatch when some cells are NaN), and the no-data fill.
#pragma once
#include "plot/colormap.hpp"
#include "plot/detail/canvas.hpp"
#include "plot/detail/frame.hpp"

namespace demdfn::plot::detail {

struct ColorBarPlan {
  double lo = 0, hi = 1;   // value range (data units)
  AxisTicks axis;          // ticks in printed units (value * scale)
  double label_width = 0;  // widest text right of the ticks
  double reserve = 0;      // pixels needed right of the plot area
  bool no_data = false;    // draw the "no data" swatch
  bool hatched = false;
};

// Plans the bar for a plot about `plot_height` pixels tall (the ticks are refitted to the real
// height when drawn, as long as their labels fit the reserved width).
ColorBarPlan plan_colorbar(const Style& st, const ColorScale& scale, double lo, double hi,
                           double plot_height, bool no_data, bool hatched);

void draw_colorbar(Canvas& canvas, const Frame& frame, const ColorScale& scale,
                   const ColorBarPlan& plan);

// Fills pixels [x0, x1) x [y0, y1) as "no data": flat light grey, or white with grey 45-degree
// hatching aligned to the picture (so neighbouring cells join up).
void fill_no_data(Canvas& canvas, int x0, int y0, int x1, int y1, bool hatched, double unit);

}  // namespace demdfn::plot::detail
