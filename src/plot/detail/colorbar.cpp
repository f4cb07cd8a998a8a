#include "plot/detail/colorbar.hpp"

#include <algorithm>
#include <cmath>

namespace demdfn::plot::detail {

namespace {

constexpr const char* kNoData = "no data";

double bar_width(const Style& st) {
  return std::round(0.95 * line_height(st.label));
}

AxisTicks bar_axis(const Style& st, const ColorScale& s, double lo, double hi, double height) {
  AxisTicks a;
  a.lo = lo * s.scale;
  a.hi = hi * s.scale;
  const int count = std::clamp(static_cast<int>(height / (3.5 * line_height(st.tick))) + 1, 2, 9);
  a.ticks = nice_ticks(a.lo, a.hi, count);
  a.labels = tick_labels(a.ticks);
  return a;
}

double widest(const std::vector<std::string>& labels, const Font& font) {
  double w = 0;
  for (const auto& s : labels) w = std::max(w, text_width(s, font));
  return w;
}

}  // namespace

ColorBarPlan plan_colorbar(const Style& st, const ColorScale& scale, double lo, double hi,
                           double plot_height, bool no_data, bool hatched) {
  ColorBarPlan p;
  p.lo = lo;
  p.hi = hi;
  p.no_data = no_data;
  p.hatched = hatched;
  p.axis = bar_axis(st, scale, lo, hi, plot_height);
  p.label_width = widest(p.axis.labels, st.tick);
  if (no_data) p.label_width = std::max(p.label_width, text_width(kNoData, st.tick));
  p.reserve = 2.0 * st.gap + bar_width(st) + st.tick_len + 0.5 * st.gap + p.label_width +
              (scale.label.empty() ? 0.0 : st.gap + line_height(st.label));
  return p;
}

void draw_colorbar(Canvas& c, const Frame& f, const ColorScale& scale, const ColorBarPlan& p) {
  const Style& st = f.style;
  c.unclip();
  const double bw = bar_width(st);
  const double x0 = std::round(f.plot.x1 + 2.0 * st.gap), x1 = x0 + bw;
  // The swatch sits far enough below the bar that its text clears the lowest tick label.
  const double swatch = p.no_data ? bw + std::max(1.5 * st.gap, 1.3 * line_height(st.tick)) : 0.0;
  const double y0 = std::round(f.plot.y0), y1 = std::round(f.plot.y1 - swatch);
  const Rect bar{x0, y0, x1, y1};
  const auto& table = colormap_table(scale.map);
  for (int row = static_cast<int>(y0); row < static_cast<int>(y1); ++row) {
    const double t = (y1 - (row + 0.5)) / (y1 - y0);
    const auto k = static_cast<std::size_t>(std::clamp(std::lround(t * 255.0), 0L, 255L));
    c.fill_pixels(static_cast<int>(x0), row, static_cast<int>(x1), row + 1, table[k]);
  }
  c.rect_outline(bar, colors::text, st.frame_width);

  AxisTicks axis = bar_axis(st, scale, p.lo, p.hi, bar.h());
  if (widest(axis.labels, st.tick) > p.label_width + 0.5) axis = p.axis;
  const double lx = x1 + st.tick_len + 0.5 * st.gap;
  for (std::size_t k = 0; k < axis.ticks.values.size(); ++k) {
    const double y = y1 - (axis.ticks.values[k] - axis.lo) / (axis.hi - axis.lo) * bar.h();
    c.line({x1, y}, {x1 + st.tick_len, y}, colors::text, st.frame_width);
    c.text(axis.labels[k], {lx, y}, HAlign::left, VAlign::middle, st.tick, colors::text);
  }
  if (p.no_data) {
    const double sy0 = std::round(f.plot.y1 - bw);
    fill_no_data(c, static_cast<int>(x0), static_cast<int>(sy0), static_cast<int>(x1),
                 static_cast<int>(std::round(f.plot.y1)), p.hatched, st.unit);
    c.rect_outline({x0, sy0, x1, std::round(f.plot.y1)}, colors::text, st.frame_width);
    c.text(kNoData, {lx, 0.5 * (sy0 + f.plot.y1)}, HAlign::left, VAlign::middle, st.tick,
           colors::text);
  }
  if (!scale.label.empty()) {
    const Font font = fit_font(scale.label, st.label, bar.h());
    c.text_vertical(
        scale.label,
        {lx + p.label_width + st.gap + 0.5 * line_height(st.label), 0.5 * (bar.y0 + bar.y1)}, font,
        colors::text);
  }
}

void fill_no_data(Canvas& c, int x0, int y0, int x1, int y1, bool hatched, double unit) {
  if (!hatched) {
    c.fill_pixels(x0, y0, x1, y1, colors::no_data);
    return;
  }
  c.fill_pixels(x0, y0, x1, y1, colors::white);
  const int period = std::max(6, static_cast<int>(std::lround(9 * unit)));
  const int stroke = std::max(1, static_cast<int>(std::lround(1.3 * unit)));
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      if (((x + y) % period + period) % period < stroke) c.set_pixel(x, y, colors::hatch);
}

}  // namespace demdfn::plot::detail
