#include "plot/ternary_plot.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "plot/detail/canvas.hpp"
#include "plot/detail/frame.hpp"

namespace demdfn::plot {

namespace {

using namespace detail;

struct TernaryLayout {
  Style style;
  Pixel top, left, right;  // the corners of components a, b, c
};

TernaryLayout layout(const TernaryPlot& t, int width, int height) {
  if (width < 300 || height < 300 || width > 20000 || height > 20000)
    throw Error(fmt::format("figure size {} x {} pixels is outside 300 x 300 .. 20000 x 20000",
                            width, height));
  TernaryLayout L;
  L.style = Style::for_size(width, height);
  const Style& st = L.style;
  double top = st.pad;
  if (!t.title.empty()) top += line_height(st.title) + st.gap;
  if (!t.subtitle.empty()) top += line_height(st.label) + st.gap;
  top += line_height(st.label) + 2 * st.gap;  // the top corner's name
  double side_room = 0;
  for (const std::string& s : {t.corners[1], t.corners[2]})
    side_room = std::max(side_room, 0.5 * text_width(s, st.label));
  side_room = std::max(side_room, text_width("100", st.tick)) + st.pad + st.gap;
  const double bottom = st.pad + 2 * line_height(st.label) + 3 * st.gap;
  const double w = std::min(width - 2 * side_room, (height - top - bottom) * 2.0 / std::sqrt(3.0));
  if (w < 100) throw Error("ternary plot: the figure is too small");
  const double h = w * std::sqrt(3.0) / 2.0;
  const double x0 = 0.5 * (width - w);
  const double y1 = top + h + 0.5 * (height - top - bottom - h);
  L.left = {x0, y1};
  L.right = {x0 + w, y1};
  L.top = {x0 + 0.5 * w, y1 - h};
  return L;
}

Pixel place(const TernaryLayout& L, double a, double b, double c) {
  const double s = a + b + c;
  if (!(s > 0.0) || a < 0 || b < 0 || c < 0)
    throw Error(fmt::format("ternary plot: amounts ({}, {}, {}) must be >= 0 with a positive sum",
                            a, b, c));
  a /= s;
  b /= s;
  c /= s;
  return {a * L.top.x + b * L.left.x + c * L.right.x, a * L.top.y + b * L.left.y + c * L.right.y};
}

void grid(Canvas& cv, const TernaryLayout& L) {
  const Style& st = L.style;
  for (int k = 1; k < 10; ++k) {
    const double f = k / 10.0;
    // Lines of constant a, b and c.
    cv.line(place(L, f, 1 - f, 0), place(L, f, 0, 1 - f), colors::grid, st.px(1.2));
    cv.line(place(L, 1 - f, f, 0), place(L, 0, f, 1 - f), colors::grid, st.px(1.2));
    cv.line(place(L, 1 - f, 0, f), place(L, 0, 1 - f, f), colors::grid, st.px(1.2));
  }
  cv.polyline({L.top, L.left, L.right, L.top}, colors::text, std::max(1.0, st.px(1.5)));
  // Percentages of each component along the edge where it grows (every 20 %).
  for (int k = 2; k < 10; k += 2) {
    const double f = k / 10.0;
    const std::string s = fmt::format("{}", k * 10);
    const Pixel pa = place(L, f, 0, 1 - f), pb = place(L, 1 - f, f, 0), pc = place(L, 0, 1 - f, f);
    cv.text(s, {pa.x + st.gap, pa.y}, HAlign::left, VAlign::middle, st.tick, colors::reference);
    cv.text(s, {pb.x - st.gap, pb.y}, HAlign::right, VAlign::middle, st.tick, colors::reference);
    cv.text(s, {pc.x, pc.y + st.gap}, HAlign::centre, VAlign::top, st.tick, colors::reference);
  }
}

}  // namespace

Pixel TernaryPlot::pixel_of(double a, double b, double c, int width, int height) const {
  return place(layout(*this, width, height), a, b, c);
}

void TernaryPlot::save_png(const std::string& path, int width, int height) const {
  const TernaryLayout L = layout(*this, width, height);
  const Style& st = L.style;
  Canvas cv(width, height);
  grid(cv, L);
  for (const TernaryCurve& k : curves) {
    if (k.a.size() != k.b.size() || k.a.size() != k.c.size())
      throw Error(fmt::format("ternary curve '{}': a, b and c have different lengths", k.label));
    std::vector<Pixel> pts;
    for (std::size_t j = 0; j < k.a.size(); ++j) pts.push_back(place(L, k.a[j], k.b[j], k.c[j]));
    cv.polyline(pts, k.color, st.px(1.6), k.dashed);
    if (!pts.empty() && !k.label.empty())
      cv.text(k.label, {pts.back().x + 0.5 * st.gap, pts.back().y - 0.5 * st.gap}, HAlign::left,
              VAlign::bottom, st.tick, k.color);
  }
  for (const TernaryPoint& p : points) {
    const Pixel q = place(L, p.a, p.b, p.c);
    cv.marker(p.marker, q, st.px(p.size), palette_color(p.color), colors::white, st.px(1.5));
    if (!p.label.empty())
      cv.text(p.label, {q.x + 0.6 * st.px(p.size) + 0.5 * st.gap, q.y}, HAlign::left,
              VAlign::middle, st.legend, colors::text);
  }
  cv.text(corners[0], {L.top.x, L.top.y - st.gap}, HAlign::centre, VAlign::bottom, st.label,
          colors::text);
  const double below = L.left.y + line_height(st.tick) + 2 * st.gap;
  cv.text(corners[1], {L.left.x, below}, HAlign::centre, VAlign::top, st.label, colors::text);
  cv.text(corners[2], {L.right.x, below}, HAlign::centre, VAlign::top, st.label, colors::text);
  double y = st.pad;
  if (!title.empty()) {
    cv.text(title, {0.5 * width, y}, HAlign::centre, VAlign::top,
            fit_font(title, st.title, width - 2 * st.pad), colors::text);
    y += line_height(st.title) + st.gap;
  }
  if (!subtitle.empty())
    cv.text(subtitle, {0.5 * width, y}, HAlign::centre, VAlign::top,
            fit_font(subtitle, st.label, width - 2 * st.pad), colors::text);
  cv.save_png(path);
}

}  // namespace demdfn::plot
