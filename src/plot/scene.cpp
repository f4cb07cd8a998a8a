#include "plot/scene.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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
  std::optional<ColorBarPlan> bar;
  std::vector<LegendEntry> entries;
  LegendLayout legend;
  Pixel legend_at;
};

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(double x, double y, double r = 0.0) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r)) return;
    x0 = std::min(x0, x - r);
    x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r);
    y1 = std::max(y1, y + r);
  }
};

void check(const SceneImage& s) {
  const Disks& d = s.disks;
  const std::size_t n = d.x.size();
  auto bad = [&](std::size_t m, const char* what) {
    if (m != 0 && m != n)
      throw Error(fmt::format("scene '{}': {} disks but {} {}", s.title, n, m, what));
  };
  if (d.y.size() != n || d.r.size() != n)
    throw Error(fmt::format("scene '{}': disk arrays x, y, r have lengths {}, {}, {}", s.title, n,
                            d.y.size(), d.r.size()));
  bad(d.value.size(), "values");
  bad(d.category.size(), "categories");
}

Rgb category_color(const Disks& d, int c) {
  if (c >= 0 && static_cast<std::size_t>(c) < d.category_colors.size())
    return d.category_colors[static_cast<std::size_t>(c)];
  return palette_color(c);
}

Box bounds(const SceneImage& s) {
  Box b;
  const Disks& d = s.disks;
  for (std::size_t k = 0; k < d.x.size(); ++k) b.add(d.x[k], d.y[k], d.r[k]);
  const Overlays& o = s.overlays;
  for (const auto& g : o.segments) {
    for (std::size_t k = 0; k < std::min(g.x0.size(), g.y0.size()); ++k) b.add(g.x0[k], g.y0[k]);
    for (std::size_t k = 0; k < std::min(g.x1.size(), g.y1.size()); ++k) b.add(g.x1[k], g.y1[k]);
  }
  for (const auto& l : o.polylines)
    for (std::size_t k = 0; k < std::min(l.x.size(), l.y.size()); ++k) b.add(l.x[k], l.y[k]);
  for (const auto& c : o.circles)
    for (std::size_t k = 0; k < std::min({c.x.size(), c.y.size(), c.r.size()}); ++k)
      b.add(c.x[k], c.y[k], c.r[k]);
  for (const auto& m : o.markers)
    for (std::size_t k = 0; k < std::min(m.x.size(), m.y.size()); ++k) b.add(m.x[k], m.y[k]);
  for (const auto& t : o.labels) b.add(t.x, t.y);
  return b;
}

Layout make_layout(const SceneImage& s, int width, int height) {
  check(s);
  Layout L;
  FrameRequest& rq = L.request;
  rq.title = s.title;
  rq.x_label = s.x_axis.label;
  rq.y_label = s.y_axis.label;
  const Box b = bounds(s);
  // Pad both axes by the same physical length so that the margins look even.
  Axis xa = s.x_axis, ya = s.y_axis;
  const double pad = std::max(xa.padding, ya.padding) * std::max(b.x1 - b.x0, b.y1 - b.y0);
  xa.padding = ya.padding = 0.0;
  std::tie(rq.x_lo, rq.x_hi) = axis_limits(xa, b.x0 - pad, b.x1 + pad);
  std::tie(rq.y_lo, rq.y_hi) = axis_limits(ya, b.y0 - pad, b.y1 + pad);
  rq.x_scale = s.x_axis.scale;
  rq.y_scale = s.y_axis.scale;
  rq.y_reversed = s.y_axis.reversed;
  rq.equal_aspect = true;

  const Style st = Style::for_size(width, height);
  const Disks& d = s.disks;
  if (!d.value.empty()) {
    const bool any_nan =
        std::any_of(d.value.begin(), d.value.end(), [](double v) { return !std::isfinite(v); });
    const auto [lo, hi] = color_range(s.color, d.value);
    L.bar = plan_colorbar(st, s.color, lo, hi, 0.75 * height, any_nan, false);
    rq.right_reserve = L.bar->reserve;
  } else if (!d.category.empty()) {
    int top = -1;
    for (int c : d.category) top = std::max(top, c);
    std::vector<bool> used(static_cast<std::size_t>(top + 1), false);
    for (int c : d.category)
      if (c >= 0) used[static_cast<std::size_t>(c)] = true;
    for (int c = 0; c <= top; ++c) {
      if (!used[static_cast<std::size_t>(c)]) continue;
      const auto k = static_cast<std::size_t>(c);
      LegendEntry e{k < d.category_names.size() ? d.category_names[k] : fmt::format("{}", c),
                    LegendEntry::Kind::patch, category_color(d, c)};
      L.entries.push_back(e);
    }
  }
  overlay_legend(s.overlays, st, L.entries);
  const LegendPlace place = L.entries.empty() ? LegendPlace::none : s.legend;
  L.legend = plan_legend(L.entries, place, st, width, rq);
  L.frame = layout_frame(rq, width, height);
  const Frame& f = L.frame;
  std::vector<Pixel> samples;
  if (legend_inside(place)) {
    overlay_samples(f, s.overlays, samples);
    for (std::size_t k = 0; k < d.x.size(); k += std::max<std::size_t>(1, d.x.size() / 4000))
      samples.push_back(f.to_pixel(d.x[k], d.y[k]));
  }
  L.legend_at = legend_origin(f, L.legend, place, (L.bar ? L.bar->reserve : 0.0), samples);
  if (place == LegendPlace::none) L.entries.clear();
  return L;
}

Rgb darker(Rgb c) {
  auto f = [](std::uint8_t v) { return static_cast<std::uint8_t>(v * 0.72); };
  return {f(c.r), f(c.g), f(c.b)};
}

}  // namespace

Pixel SceneImage::pixel_of(double x, double y, int width, int height) const {
  return make_layout(*this, width, height).frame.to_pixel(x, y);
}

void SceneImage::save_png(const std::string& path, int width, int height) const {
  const Layout L = make_layout(*this, width, height);
  const Frame& f = L.frame;
  Canvas c(width, height);
  c.clip_to(f.plot);
  const Disks& d = disks;
  const double ppu = f.x_pixels_per_unit();
  const double outline = std::max(1.0, f.style.px(1.0));
  for (std::size_t k = 0; k < d.x.size(); ++k) {
    Rgb col = d.color;
    if (!d.value.empty()) {
      const double v = d.value[k];
      col = std::isfinite(v) ? map_color(color.map, (v - L.bar->lo) / (L.bar->hi - L.bar->lo))
                             : colors::no_data;
    } else if (!d.category.empty()) {
      col = category_color(d, d.category[k]);
    }
    const Pixel p = f.to_pixel(d.x[k], d.y[k]);
    const double r = d.r[k] * ppu;
    if (d.outlines && r >= 3.0) {
      c.disk(p, r, darker(col));
      c.disk(p, r - outline, col);
    } else {
      c.disk(p, r, col);
    }
  }
  draw_overlays(c, f, overlays);
  draw_axes(c, f, L.request);
  if (L.bar) draw_colorbar(c, f, color, *L.bar);
  draw_legend(c, L.entries, f.style, L.legend, L.legend_at);
  c.save_png(path);
}

}  // namespace demdfn::plot
