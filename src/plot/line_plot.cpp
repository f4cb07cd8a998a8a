#include "plot/line_plot.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/error.hpp"
#include "plot/detail/canvas.hpp"
#include "plot/detail/frame.hpp"
#include "plot/detail/legend.hpp"
#include "plot/detail/overlay_draw.hpp"

namespace demdfn::plot {

namespace {

using namespace detail;

struct Layout {
  FrameRequest request;
  Frame frame;
  std::vector<LegendEntry> entries;
  LegendLayout legend;
  Pixel legend_at;
};

struct Span {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

Rgb series_color(const Series& s, std::size_t k) {
  return palette_color(s.color >= 0 ? s.color : static_cast<int>(k));
}

bool has_line(LineStyle s) {
  return s != LineStyle::markers;
}
bool has_markers(LineStyle s) {
  return s == LineStyle::markers || s == LineStyle::line_and_markers;
}

std::vector<Pixel> series_pixels(const Frame& f, const Series& s) {
  std::vector<Pixel> p(s.x.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < p.size(); ++k) {
    p[k] = std::isfinite(s.x[k]) && std::isfinite(s.y[k]) ? f.to_pixel(s.x[k], s.y[k])
                                                          : Pixel{nan, nan};
  }
  return p;
}

// Pixels covered by the data: points, lines sampled every few pixels, annotated points and
// reference lines. Legends and labels go where they cover the fewest.
std::vector<Pixel> data_samples(const LinePlot& plot, const Frame& f) {
  std::vector<Pixel> out;
  for (const Series& s : plot.series) {
    const auto p = series_pixels(f, s);
    for (std::size_t k = 0; k < p.size(); ++k) {
      out.push_back(p[k]);
      if (k > 0 && has_line(s.style)) sample_segment(p[k - 1], p[k], out);
    }
  }
  for (const auto& a : plot.annotations) out.push_back(f.to_pixel(a.x, a.y));
  for (const auto& r : plot.horizontal_lines) {
    const double y = f.to_pixel(0, r.value).y;
    sample_segment({f.plot.x0, y}, {f.plot.x1, y}, out, 8.0);
  }
  for (const auto& r : plot.vertical_lines) {
    const double x = f.to_pixel(r.value, 0).x;
    sample_segment({x, f.plot.y0}, {x, f.plot.y1}, out, 8.0);
  }
  return out;
}

Layout make_layout(const LinePlot& plot, int width, int height) {
  for (const Series& s : plot.series)
    if (s.x.size() != s.y.size())
      throw Error(fmt::format("line plot series '{}': {} x values but {} y values", s.name,
                              s.x.size(), s.y.size()));
  for (const Band& b : plot.bands)
    if (b.x.size() != b.lo.size() || b.x.size() != b.hi.size())
      throw Error(fmt::format("line plot band: {} x values but {} lower and {} upper values",
                              b.x.size(), b.lo.size(), b.hi.size()));
  Span xs, ys;
  // On a log axis only positive values are drawn, so only they set the limits.
  const auto drawn = [&](double x, double y) {
    return std::isfinite(x) && std::isfinite(y) && (!plot.x_axis.log || x > 0.0) &&
           (!plot.y_axis.log || y > 0.0);
  };
  for (const Band& b : plot.bands)
    for (std::size_t k = 0; k < b.x.size(); ++k)
      if (drawn(b.x[k], b.lo[k]) && drawn(b.x[k], b.hi[k])) {
        xs.add(b.x[k]);
        ys.add(b.lo[k]);
        ys.add(b.hi[k]);
      }
  for (const Series& s : plot.series)
    for (std::size_t k = 0; k < s.x.size(); ++k)
      if (drawn(s.x[k], s.y[k])) {
        xs.add(s.x[k]);
        ys.add(s.y[k]);
      }
  for (const auto& r : plot.vertical_lines) xs.add(r.value);
  for (const auto& r : plot.horizontal_lines) ys.add(r.value);
  for (const auto& a : plot.annotations) {
    xs.add(a.x);
    ys.add(a.y);
  }
  Layout L;
  FrameRequest& rq = L.request;
  rq.title = plot.title;
  rq.x_label = plot.x_axis.label;
  rq.y_label = plot.y_axis.label;
  std::tie(rq.x_lo, rq.x_hi) = plot.x_axis.log ? log_axis_limits(plot.x_axis, xs.lo, xs.hi)
                                               : axis_limits(plot.x_axis, xs.lo, xs.hi);
  std::tie(rq.y_lo, rq.y_hi) = plot.y_axis.log ? log_axis_limits(plot.y_axis, ys.lo, ys.hi)
                                               : axis_limits(plot.y_axis, ys.lo, ys.hi);
  rq.x_scale = plot.x_axis.scale;
  rq.y_scale = plot.y_axis.scale;
  rq.x_log = plot.x_axis.log;
  rq.y_log = plot.y_axis.log;
  rq.y_reversed = plot.y_axis.reversed;

  const Style st = Style::for_size(width, height);
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    if (s.name.empty()) continue;
    LegendEntry e{s.name, LegendEntry::Kind::line, series_color(s, k), st.px(s.width),
                  s.style == LineStyle::dashed};
    if (s.style == LineStyle::markers) e.kind = LegendEntry::Kind::marker;
    if (s.style == LineStyle::line_and_markers) e.kind = LegendEntry::Kind::line_marker;
    e.marker = s.marker;
    e.marker_size = st.px(s.marker_size);
    L.entries.push_back(e);
  }
  const LegendPlace place = L.entries.empty() ? LegendPlace::none : plot.legend;
  L.legend = plan_legend(L.entries, place, st, width, rq);
  L.frame = layout_frame(rq, width, height);
  const Frame& f = L.frame;
  std::vector<Pixel> samples;
  if (legend_inside(place)) samples = data_samples(plot, f);
  L.legend_at = legend_origin(f, L.legend, place, 0.0, samples);
  if (place == LegendPlace::best && covered_samples(f, L.legend, L.legend_at, samples) > 0) {
    // No free corner: put the legend beside the plot rather than over the data.
    FrameRequest beside = rq;
    L.legend = plan_legend(L.entries, LegendPlace::outside_right, st, width, beside);
    L.request = beside;
    L.frame = layout_frame(beside, width, height);
    L.legend_at = legend_origin(L.frame, L.legend, LegendPlace::outside_right, 0.0, {});
  }
  if (place == LegendPlace::none) L.entries.clear();
  return L;
}

}  // namespace

Series& LinePlot::add(std::string name, std::vector<double> x, std::vector<double> y,
                      LineStyle style) {
  Series s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = style;
  series.push_back(std::move(s));
  return series.back();
}

Pixel LinePlot::pixel_of(double x, double y, int width, int height) const {
  return make_layout(*this, width, height).frame.to_pixel(x, y);
}

void LinePlot::save_png(const std::string& path, int width, int height) const {
  const Layout L = make_layout(*this, width, height);
  const Frame& f = L.frame;
  const Style& st = f.style;
  Canvas c(width, height);
  c.clip_to(f.plot);
  if (grid) draw_grid(c, f);
  const double ref_w = std::max(1.0, st.px(1.5));
  for (const auto& r : vertical_lines) {
    const double px = f.to_pixel(r.value, 0).x;
    c.polyline({{px, f.plot.y0}, {px, f.plot.y1}}, r.color, ref_w, r.dashed);
  }
  for (const auto& r : horizontal_lines) {
    const double py = f.to_pixel(0, r.value).y;
    c.polyline({{f.plot.x0, py}, {f.plot.x1, py}}, r.color, ref_w, r.dashed);
  }
  for (const Band& b : bands) {
    std::vector<std::vector<Pixel>> quads;
    for (std::size_t k = 0; k + 1 < b.x.size(); ++k) {
      const double v[] = {b.x[k], b.lo[k], b.hi[k], b.x[k + 1], b.lo[k + 1], b.hi[k + 1]};
      if (!std::all_of(std::begin(v), std::end(v), [](double q) { return std::isfinite(q); }))
        continue;
      quads.push_back({f.to_pixel(b.x[k], b.lo[k]), f.to_pixel(b.x[k + 1], b.lo[k + 1]),
                       f.to_pixel(b.x[k + 1], b.hi[k + 1]), f.to_pixel(b.x[k], b.hi[k])});
    }
    c.translucent_polygons(quads, palette_color(b.color), b.alpha);
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    const auto p = series_pixels(f, s);
    const Rgb col = series_color(s, k);
    if (has_line(s.style)) c.polyline(p, col, st.px(s.width), s.style == LineStyle::dashed);
    if (has_markers(s.style))
      for (const Pixel& q : p)
        if (std::isfinite(q.x) && std::isfinite(q.y))
          c.marker(s.marker, q, st.px(s.marker_size), col, colors::white, std::max(1.0, st.px(1)));
  }
  for (const auto& a : annotations)
    c.marker(a.marker, f.to_pixel(a.x, a.y), st.px(a.marker_size), a.color, colors::white,
             std::max(1.0, st.px(1.5)));
  draw_axes(c, f, L.request);

  // Labels go to the candidate spot covering the least data (and not the legend).
  std::vector<Pixel> samples = data_samples(*this, f);
  if (!L.entries.empty())
    for (double y = L.legend_at.y; y <= L.legend_at.y + L.legend.h; y += 6.0)
      sample_segment({L.legend_at.x, y}, {L.legend_at.x + L.legend.w, y}, samples, 6.0);
  const double cap = cap_height(st.legend), g = st.gap;
  auto label = [&](const std::string& text, const std::vector<LabelSpot>& spots) {
    if (text.empty()) return;
    const LabelSpot s = least_covered(st, text, spots, f.plot, samples);
    draw_label(c, st, text, s.at, s.side, true, colors::text, f.plot);
  };
  using S = LabelSide;
  for (const auto& r : vertical_lines) {
    const double x = f.to_pixel(r.value, 0).x;
    const double top = f.plot.y0 + g + 0.5 * cap, low = f.plot.y1 - g - cap;
    label(r.label,
          {{{x, top}, S::right}, {{x, top}, S::left}, {{x, low}, S::right}, {{x, low}, S::left}});
  }
  for (const auto& r : horizontal_lines) {
    const double y = f.to_pixel(0, r.value).y;
    const double above = y - 0.5 * g - 0.5 * cap, below = y + g + 0.5 * cap;
    const double right = f.plot.x1 - 0.5 * g, left = f.plot.x0 + 0.5 * g;
    label(r.label, {{{right, above}, S::left},
                    {{right, below}, S::left},
                    {{left, above}, S::right},
                    {{left, below}, S::right}});
  }
  for (const auto& a : annotations) {
    const Pixel p = f.to_pixel(a.x, a.y);
    const double h = 0.5 * st.px(a.marker_size);
    const double up = p.y - h - 0.5 * cap, down = p.y + h + 0.5 * cap, far = 2.0 * cap;
    label(a.text, {{{p.x + h, up}, S::right},
                   {{p.x - h, up}, S::left},
                   {{p.x + h, down}, S::right},
                   {{p.x - h, down}, S::left},
                   {{p.x + h, down + far}, S::right},
                   {{p.x - h, down + far}, S::left},
                   {{p.x + h, up - far}, S::right},
                   {{p.x - h, up - far}, S::left}});
  }
  draw_legend(c, L.entries, st, L.legend, L.legend_at);
  c.save_png(path);
}

}  // namespace demdfn::plot
