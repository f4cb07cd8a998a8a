#include "plot/detail/frame.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace demdfn::plot::detail {

namespace {

AxisTicks make_axis(double lo, double hi, int max_count, bool log) {
  AxisTicks a;
  a.lo = lo;
  a.hi = hi;
  if (log) {
    a.ticks = log_ticks(lo, hi);
    for (double v : a.ticks.values) a.labels.push_back(format_number(std::pow(10.0, v), 6));
    return a;
  }
  a.ticks = nice_ticks(lo, hi, max_count);
  a.labels = tick_labels(a.ticks);
  return a;
}

double widest(const std::vector<std::string>& labels, const Font& font) {
  double w = 0;
  for (const auto& s : labels) w = std::max(w, text_width(s, font));
  return w;
}

// x ticks: as many as fit with at least 1.5 label heights of space between neighbours.
AxisTicks fit_x_axis(double lo, double hi, double length, const Style& st, bool log) {
  if (log) return make_axis(lo, hi, 0, true);
  const double lh = line_height(st.tick);
  int count = std::clamp(static_cast<int>(length / (5.0 * lh)) + 1, 2, 11);
  for (;; --count) {
    AxisTicks a = make_axis(lo, hi, count, false);
    const double spacing = a.ticks.step / (hi - lo) * length;
    if (count <= 2 || spacing >= widest(a.labels, st.tick) + 1.5 * lh) return a;
  }
}

AxisTicks fit_y_axis(double lo, double hi, double length, const Style& st, bool log) {
  const double lh = line_height(st.tick);
  return make_axis(lo, hi, std::clamp(static_cast<int>(length / (4.0 * lh)) + 1, 2, 9), log);
}

}  // namespace

Style Style::for_size(int width, int height) {
  Style s;
  // Below the reference size everything shrinks more slowly than the picture, so that small
  // figures keep legible text and visible lines.
  const double linear = std::clamp(std::min(width / 1200.0, height / 800.0), 0.3, 4.0);
  s.unit = linear >= 1.0 ? linear : std::pow(linear, 0.6);
  const int thick = s.unit > 1.45 ? 2 : 1;
  s.tick = {0.66 * s.unit, thick};
  s.legend = {0.66 * s.unit, thick};
  s.label = {0.76 * s.unit, thick};
  s.title = {0.90 * s.unit, thick};
  s.pad = 18 * s.unit;
  s.gap = 9 * s.unit;
  s.tick_len = 6 * s.unit;
  s.frame_width = std::max(1.0, std::round(1.2 * s.unit));
  return s;
}

Font fit_font(const std::string& text, Font font, double max_width) {
  const double full = font.scale;
  while (font.scale > 0.6 * full && text_width(text, font) > max_width) font.scale *= 0.95;
  return font;
}

Frame layout_frame(const FrameRequest& rq, int width, int height) {
  if (width < 200 || height < 150 || width > 20000 || height > 20000)
    throw Error(fmt::format("figure size {} x {} pixels is outside 200 x 150 .. 20000 x 20000",
                            width, height));
  Frame f;
  f.width = width;
  f.height = height;
  f.style = Style::for_size(width, height);
  f.x_scale = rq.x_scale;
  f.y_scale = rq.y_scale;
  f.x_log = rq.x_log;
  f.y_log = rq.y_log;
  f.y_reversed = rq.y_reversed;
  const Style& st = f.style;
  const double lh_tick = line_height(st.tick), lh_label = line_height(st.label);
  const double top = st.pad + (rq.title.empty() ? 0.5 * lh_tick : line_height(st.title) + st.gap);
  const double axis_text =
      st.tick_len + 0.5 * st.gap + lh_tick + (rq.x_label.empty() ? 0.0 : st.gap + lh_label);
  const double bottom = st.pad + rq.bottom_reserve + axis_text;
  const double left_fixed =
      st.pad + (rq.y_label.empty() ? 0.0 : lh_label + st.gap) + 0.5 * st.gap + st.tick_len;
  const double xd0 = f.x_display(rq.x_lo), xd1 = f.x_display(rq.x_hi);
  const double yd0 = f.y_display(rq.y_lo), yd1 = f.y_display(rq.y_hi);
  if (!std::isfinite(xd0 + xd1 + yd0 + yd1))
    throw Error("figure: a logarithmic axis needs positive limits");

  double ylw = 0, overflow = 0;
  for (int pass = 0; pass < 6; ++pass) {
    Rect avail{left_fixed + ylw, top, width - std::max(st.pad + rq.right_reserve, overflow),
               height - bottom};
    if (avail.w() < 40 || avail.h() < 40)
      throw Error(
          fmt::format("figure size {} x {} pixels leaves no room for the plot", width, height));
    Rect plot = avail;
    if (rq.equal_aspect) {
      const double aspect = (rq.x_hi - rq.x_lo) / (rq.y_hi - rq.y_lo);  // physical
      if (avail.w() / avail.h() > aspect) {
        const double w = avail.h() * aspect;
        plot.x0 += 0.5 * (avail.w() - w);
        plot.x1 = plot.x0 + w;
      } else {
        const double h = avail.w() / aspect;
        plot.y0 += 0.5 * (avail.h() - h);
        plot.y1 = plot.y0 + h;
      }
    }
    f.plot = plot;
    f.x = fit_x_axis(xd0, xd1, plot.w(), st, rq.x_log);
    f.y = fit_y_axis(yd0, yd1, plot.h(), st, rq.y_log);
    const double new_ylw = widest(f.y.labels, st.tick);
    // The last x tick label may stick out right of the plot; keep it inside the picture.
    double new_overflow = 0;
    if (!f.x.labels.empty()) {
      const double last = f.display_to_pixel(f.x.ticks.values.back(), yd0).x;
      const double half = 0.5 * text_width(f.x.labels.back(), st.tick);
      new_overflow = st.pad + std::max(0.0, half - (plot.x1 - last));
    }
    const bool stable = std::abs(new_ylw - ylw) < 0.5 && std::abs(new_overflow - overflow) < 0.5;
    ylw = new_ylw;
    overflow = std::max(overflow, new_overflow);
    if (stable) break;
  }
  f.y_label_width = widest(f.y.labels, st.tick);
  f.below_axis = f.plot.y1 + axis_text;
  return f;
}

void draw_grid(Canvas& c, const Frame& f) {
  const double w = std::max(1.0, std::round(f.style.unit));
  for (double v : f.x.ticks.values) {
    const double px = f.display_to_pixel(v, f.y.lo).x;
    c.line({px, f.plot.y0}, {px, f.plot.y1}, colors::grid, w);
  }
  for (double v : f.y.ticks.values) {
    const double py = f.display_to_pixel(f.x.lo, v).y;
    c.line({f.plot.x0, py}, {f.plot.x1, py}, colors::grid, w);
  }
}

void draw_axes(Canvas& c, const Frame& f, const FrameRequest& rq) {
  const Style& st = f.style;
  const Rect& p = f.plot;
  c.unclip();
  c.rect_outline(p, colors::text, st.frame_width);
  for (std::size_t k = 0; k < f.x.ticks.values.size(); ++k) {
    const double px = f.display_to_pixel(f.x.ticks.values[k], f.y.lo).x;
    c.line({px, p.y1}, {px, p.y1 + st.tick_len}, colors::text, st.frame_width);
    c.text(f.x.labels[k], {px, p.y1 + st.tick_len + 0.5 * st.gap}, HAlign::centre, VAlign::top,
           st.tick, colors::text);
  }
  for (std::size_t k = 0; k < f.y.ticks.values.size(); ++k) {
    const double py = f.display_to_pixel(f.x.lo, f.y.ticks.values[k]).y;
    c.line({p.x0 - st.tick_len, py}, {p.x0, py}, colors::text, st.frame_width);
    c.text(f.y.labels[k], {p.x0 - st.tick_len - 0.5 * st.gap, py}, HAlign::right, VAlign::middle,
           st.tick, colors::text);
  }
  const double lh_tick = line_height(st.tick);
  if (!rq.x_label.empty()) {
    const Font font = fit_font(rq.x_label, st.label, f.width - 2 * st.pad);
    const double y = p.y1 + st.tick_len + 0.5 * st.gap + lh_tick + st.gap;
    const double half = 0.5 * text_width(rq.x_label, font);
    const double x = std::clamp(0.5 * (p.x0 + p.x1), st.pad + half, f.width - st.pad - half);
    c.text(rq.x_label, {x, y}, HAlign::centre, VAlign::top, font, colors::text);
  }
  if (!rq.y_label.empty()) {
    const Font font = fit_font(rq.y_label, st.label, f.height - 2 * st.pad);
    const double x =
        p.x0 - st.tick_len - 0.5 * st.gap - f.y_label_width - st.gap - 0.5 * line_height(st.label);
    const double half = 0.5 * text_width(rq.y_label, font);
    const double y = std::clamp(0.5 * (p.y0 + p.y1), st.pad + half, f.height - st.pad - half);
    c.text_vertical(rq.y_label, {x, y}, font, colors::text);
  }
  if (!rq.title.empty()) {
    const Font font = fit_font(rq.title, st.title, f.width - 2 * st.pad);
    const double half = 0.5 * text_width(rq.title, font);
    const double x = std::clamp(0.5 * (p.x0 + p.x1), st.pad + half, f.width - st.pad - half);
    c.text(rq.title, {x, p.y0 - st.gap}, HAlign::centre, VAlign::bottom, font, colors::text);
  }
}

}  // namespace demdfn::plot::detail
