#include "plot/field_map.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.hpp"
#include "plot/detail/canvas.hpp"
#include "plot/detail/colorbar.hpp"
#include "plot/detail/frame.hpp"
#include "plot/detail/legend.hpp"
#include "plot/detail/overlay_draw.hpp"

namespace demdfn::plot {

namespace {

using namespace detail;

struct Layout {
  FrameRequest request;
  Frame frame;
  ColorBarPlan bar;
  std::vector<LegendEntry> entries;
  LegendLayout legend;
  Pixel legend_at;
};

void check(const FieldMap& m) {
  if (m.nx <= 0 || m.ny <= 0)
    throw Error(fmt::format("field map '{}': grid of {} x {} cells is empty", m.title, m.nx, m.ny));
  if (m.values.size() != static_cast<std::size_t>(m.nx) * static_cast<std::size_t>(m.ny))
    throw Error(fmt::format("field map '{}': {} values for a {} x {} grid", m.title,
                            m.values.size(), m.nx, m.ny));
  if (!(m.x1 > m.x0) || !(m.y1 > m.y0) || !std::isfinite(m.x1 - m.x0) ||
      !std::isfinite(m.y1 - m.y0))
    throw Error(fmt::format("field map '{}': extent [{}, {}] x [{}, {}] is empty", m.title, m.x0,
                            m.x1, m.y0, m.y1));
}

Layout make_layout(const FieldMap& m, int width, int height) {
  check(m);
  Layout L;
  FrameRequest& rq = L.request;
  rq.title = m.title;
  rq.x_label = m.x_axis.label;
  rq.y_label = m.y_axis.label;
  Axis xa = m.x_axis, ya = m.y_axis;
  xa.padding = ya.padding = 0.0;
  std::tie(rq.x_lo, rq.x_hi) = axis_limits(xa, m.x0, m.x1);
  std::tie(rq.y_lo, rq.y_hi) = axis_limits(ya, m.y0, m.y1);
  rq.x_scale = m.x_axis.scale;
  rq.y_scale = m.y_axis.scale;
  rq.y_reversed = m.y_axis.reversed;
  rq.equal_aspect = true;

  const Style st = Style::for_size(width, height);
  const bool any_nan =
      std::any_of(m.values.begin(), m.values.end(), [](double v) { return !std::isfinite(v); });
  const auto [lo, hi] = color_range(m.color, m.values);
  L.bar =
      plan_colorbar(st, m.color, lo, hi, 0.75 * height, any_nan, m.no_data == NoDataStyle::hatched);
  rq.right_reserve = L.bar.reserve;

  overlay_legend(m.overlays, st, L.entries);
  const LegendPlace place = L.entries.empty() ? LegendPlace::none : m.legend;
  L.legend = plan_legend(L.entries, place, st, width, rq);
  L.frame = layout_frame(rq, width, height);
  const Frame& f = L.frame;
  std::vector<Pixel> samples;
  if (legend_inside(place)) {
    overlay_samples(f, m.overlays, samples);
  }
  L.legend_at = legend_origin(f, L.legend, place, L.bar.reserve, samples);
  if (place == LegendPlace::none) L.entries.clear();
  return L;
}

}  // namespace

FieldMap::FieldMap(int nx_, int ny_, double x0_, double x1_, double y0_, double y1_)
    : nx(nx_),
      ny(ny_),
      x0(x0_),
      x1(x1_),
      y0(y0_),
      y1(y1_),
      values(
          static_cast<std::size_t>(std::max(nx_, 0)) * static_cast<std::size_t>(std::max(ny_, 0)),
          std::numeric_limits<double>::quiet_NaN()) {}

Pixel FieldMap::pixel_of(double x, double y, int width, int height) const {
  return make_layout(*this, width, height).frame.to_pixel(x, y);
}

void FieldMap::save_png(const std::string& path, int width, int height) const {
  const Layout L = make_layout(*this, width, height);
  const Frame& f = L.frame;
  Canvas c(width, height);
  c.clip_to(f.plot);
  // Cell edges rounded to whole pixels, so that neighbouring cells share their edge exactly.
  std::vector<int> ex(nx + 1), ey(ny + 1);
  for (int i = 0; i <= nx; ++i)
    ex[i] = static_cast<int>(std::lround(f.to_pixel(x0 + (x1 - x0) * i / nx, y0).x));
  for (int j = 0; j <= ny; ++j)
    ey[j] = static_cast<int>(std::lround(f.to_pixel(x0, y0 + (y1 - y0) * j / ny).y));
  const double span = L.bar.hi - L.bar.lo;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double v = at(i, j);
      // Rows go up the picture, or down it on a reversed y axis.
      const int top = std::min(ey[j], ey[j + 1]), bottom = std::max(ey[j], ey[j + 1]);
      if (!std::isfinite(v)) {
        fill_no_data(c, ex[i], top, ex[i + 1], bottom, no_data == NoDataStyle::hatched,
                     f.style.unit);
        continue;
      }
      c.fill_pixels(ex[i], top, ex[i + 1], bottom, map_color(color.map, (v - L.bar.lo) / span));
    }
  }
  draw_overlays(c, f, overlays);
  draw_axes(c, f, L.request);
  draw_colorbar(c, f, color, L.bar);
  draw_legend(c, L.entries, f.style, L.legend, L.legend_at);
  c.save_png(path);
}

}  // namespace demdfn::plot
