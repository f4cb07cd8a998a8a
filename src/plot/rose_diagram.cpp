#include "plot/rose_diagram.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "plot/detail/canvas.hpp"
#include "plot/detail/frame.hpp"

namespace demdfn::plot {

namespace {

using namespace detail;

struct RoseLayout {
  Style style;
  Pixel centre;
  double radius = 0;  // pixels of the outer ring
  double top = 0;     // rings' value at the outer ring
  Ticks rings;
};

void check(const RoseDiagram& r) {
  if (r.edges_deg.size() != r.values.size() + 1)
    throw Error(fmt::format("rose diagram '{}': {} bins need {} edges, found {}", r.title,
                            r.values.size(), r.values.size() + 1, r.edges_deg.size()));
  for (std::size_t k = 0; k < r.edges_deg.size(); ++k) {
    const double e = r.edges_deg[k];
    if (!(e >= 0.0 && e <= 180.0) || (k > 0 && !(e > r.edges_deg[k - 1])))
      throw Error(fmt::format("rose diagram '{}': edges must ascend within [0, 180], found {}",
                              r.title, e));
  }
  for (double v : r.values)
    if (!(v >= 0.0) || !std::isfinite(v))
      throw Error(fmt::format("rose diagram '{}': values must be >= 0, found {}", r.title, v));
}

RoseLayout layout(const RoseDiagram& r, int width, int height) {
  if (width < 200 || height < 200 || width > 20000 || height > 20000)
    throw Error(fmt::format("figure size {} x {} pixels is outside 200 x 200 .. 20000 x 20000",
                            width, height));
  RoseLayout L;
  L.style = Style::for_size(width, height);
  const Style& st = L.style;
  double top = st.pad;
  if (!r.title.empty()) top += line_height(st.title) + st.gap;
  if (!r.subtitle.empty()) top += line_height(st.label) + st.gap;
  const double label_room = text_width("150", st.tick) + 2 * st.gap;
  const double bottom = st.pad + line_height(st.label) + st.gap;
  const double avail_w = width - 2 * (st.pad + label_room);
  const double avail_h = height - top - bottom - 2 * label_room;
  L.radius = 0.5 * std::min(avail_w, avail_h);
  if (L.radius < 40) throw Error("rose diagram: the figure is too small");
  L.centre = {0.5 * width, top + label_room + 0.5 * avail_h};
  const double vmax = std::max(*std::max_element(r.values.begin(), r.values.end()), 0.0);
  // Rings at nice values of the quantity; the outer one at the largest tick >= vmax.
  L.rings = nice_ticks(0.0, vmax > 0.0 ? vmax * r.value_scale : 1.0, 4);
  const double step = L.rings.step;
  L.top = std::max(step, std::ceil(vmax * r.value_scale / step - 1e-9) * step) / r.value_scale;
  return L;
}

double radius_of(const RoseLayout& L, double value) {
  return L.radius * std::sqrt(std::clamp(value / L.top, 0.0, 1.0));
}

Pixel at(const RoseLayout& L, double angle_deg, double radius) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  return {L.centre.x + radius * std::cos(a), L.centre.y - radius * std::sin(a)};
}

void sector(Canvas& c, const RoseLayout& L, double a0, double a1, double r, Rgb fill) {
  std::vector<Pixel> pts{L.centre};
  const int steps = std::max(2, static_cast<int>(std::ceil((a1 - a0) / 2.0)));
  for (int k = 0; k <= steps; ++k) pts.push_back(at(L, a0 + (a1 - a0) * k / steps, r));
  c.polygon(pts, fill);
  pts.push_back(L.centre);
  c.polyline(pts, colors::text, std::max(1.0, L.style.px(1.0)));
}

}  // namespace

Pixel RoseDiagram::pixel_of(double angle_deg, double value, int width, int height) const {
  check(*this);
  const RoseLayout L = layout(*this, width, height);
  return at(L, angle_deg, radius_of(L, value));
}

void RoseDiagram::save_png(const std::string& path, int width, int height) const {
  check(*this);
  const RoseLayout L = layout(*this, width, height);
  const Style& st = L.style;
  Canvas c(width, height);
  // Rings (equal-area radii) and spokes every 30 degrees, under the sectors.
  for (double v : L.rings.values)
    if (v > 0) c.circle(L.centre, radius_of(L, v / value_scale), colors::grid, st.px(1.2));
  c.circle(L.centre, L.radius, colors::reference, st.px(1.2));
  for (int a = 0; a < 360; a += 30) c.line(L.centre, at(L, a, L.radius), colors::grid, st.px(1.2));
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double r = radius_of(L, values[k]);
    if (!(r > 0)) continue;
    for (double flip : {0.0, 180.0})
      sector(c, L, edges_deg[k] + flip, edges_deg[k + 1] + flip, r, color);
  }
  // Angle labels (the axial angle at both ends of a spoke) and ring values along 90 + 15 deg.
  for (int a = 0; a < 360; a += 30) {
    const Pixel p = at(L, a, L.radius + st.gap + 0.5 * text_width("150", st.tick));
    c.text(fmt::format("{}", a % 180), p, HAlign::centre, VAlign::middle, st.tick, colors::text);
  }
  const auto labels = tick_labels(L.rings);
  for (std::size_t k = 0; k < L.rings.values.size(); ++k) {
    const double v = L.rings.values[k];
    if (v <= 0) continue;
    const Pixel p = at(L, 105.0, radius_of(L, v / value_scale));
    c.text(labels[k], {p.x + st.gap, p.y}, HAlign::left, VAlign::middle, st.tick,
           colors::reference);
  }
  double y = st.pad;
  if (!title.empty()) {
    c.text(title, {0.5 * width, y}, HAlign::centre, VAlign::top,
           fit_font(title, st.title, width - 2 * st.pad), colors::text);
    y += line_height(st.title) + st.gap;
  }
  if (!subtitle.empty())
    c.text(subtitle, {0.5 * width, y}, HAlign::centre, VAlign::top,
           fit_font(subtitle, st.label, width - 2 * st.pad), colors::text);
  const std::string foot = fmt::format("degrees counter-clockwise from +x; sector area ~ {}",
                                       value_label.empty() ? "value" : value_label);
  c.text(foot, {0.5 * width, height - st.pad}, HAlign::centre, VAlign::bottom,
         fit_font(foot, st.label, width - 2 * st.pad), colors::text);
  c.save_png(path);
}

}  // namespace demdfn::plot
