#include "plot/detail/overlay_draw.hpp"

#include <algorithm>
#include <cmath>

namespace demdfn::plot::detail {

namespace {

std::size_t common(std::size_t a, std::size_t b) {
  return std::min(a, b);
}

std::vector<Pixel> to_pixels(const Frame& f, const std::vector<double>& x,
                             const std::vector<double>& y) {
  std::vector<Pixel> p(common(x.size(), y.size()));
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = f.to_pixel(x[k], y[k]);
  return p;
}

}  // namespace

void draw_overlays(Canvas& c, const Frame& f, const Overlays& o) {
  const Style& st = f.style;
  c.clip_to(f.plot);
  for (const SegmentSet& s : o.segments) {
    const std::size_t n =
        common(common(s.x0.size(), s.y0.size()), common(s.x1.size(), s.y1.size()));
    for (std::size_t k = 0; k < n; ++k)
      c.line(f.to_pixel(s.x0[k], s.y0[k]), f.to_pixel(s.x1[k], s.y1[k]), s.color, st.px(s.width));
  }
  for (const Polyline& l : o.polylines)
    c.polyline(to_pixels(f, l.x, l.y), l.color, st.px(l.width), l.dashed, l.closed);
  const double ppu = f.x_pixels_per_unit();
  for (const CircleSet& s : o.circles) {
    const std::size_t n = common(common(s.x.size(), s.y.size()), s.r.size());
    for (std::size_t k = 0; k < n; ++k)
      c.circle(f.to_pixel(s.x[k], s.y[k]), s.r[k] * ppu, s.color, st.px(s.width));
  }
  for (const MarkerSet& m : o.markers) {
    const std::size_t n = common(m.x.size(), m.y.size());
    for (std::size_t k = 0; k < n; ++k)
      c.marker(m.marker, f.to_pixel(m.x[k], m.y[k]), st.px(m.size), m.color, colors::white,
               std::max(1.0, st.px(1.0)));
  }
  for (const TextLabel& t : o.labels)
    draw_label(c, st, t.text, f.to_pixel(t.x, t.y),
               t.centred ? LabelSide::centre : LabelSide::right, t.boxed, t.color, f.plot);
  c.unclip();
}

void overlay_legend(const Overlays& o, const Style& st, std::vector<LegendEntry>& out) {
  using K = LegendEntry::Kind;
  for (const SegmentSet& s : o.segments)
    if (!s.name.empty()) out.push_back({s.name, K::line, s.color, st.px(std::max(s.width, 2.0))});
  for (const Polyline& l : o.polylines)
    if (!l.name.empty()) out.push_back({l.name, K::line, l.color, st.px(l.width), l.dashed});
  for (const CircleSet& s : o.circles)
    if (!s.name.empty()) out.push_back({s.name, K::ring, s.color, st.px(s.width)});
  for (const MarkerSet& m : o.markers)
    if (!m.name.empty()) {
      LegendEntry e{m.name, K::marker, m.color};
      e.marker = m.marker;
      e.marker_size = st.px(m.size);
      out.push_back(e);
    }
}

void overlay_samples(const Frame& f, const Overlays& o, std::vector<Pixel>& out) {
  for (const SegmentSet& s : o.segments) {
    const std::size_t n =
        common(common(s.x0.size(), s.y0.size()), common(s.x1.size(), s.y1.size()));
    for (std::size_t k = 0; k < n; ++k)
      sample_segment(f.to_pixel(s.x0[k], s.y0[k]), f.to_pixel(s.x1[k], s.y1[k]), out, 8.0);
  }
  for (const Polyline& l : o.polylines) {
    const auto p = to_pixels(f, l.x, l.y);
    for (std::size_t k = 1; k < p.size(); ++k) sample_segment(p[k - 1], p[k], out);
  }
  for (const MarkerSet& m : o.markers) {
    const auto p = to_pixels(f, m.x, m.y);
    out.insert(out.end(), p.begin(), p.end());
  }
  for (const TextLabel& t : o.labels) out.push_back(f.to_pixel(t.x, t.y));
}

PlacedLabel place_label(const Style& st, const std::string& text, Pixel at, LabelSide side,
                        const Rect& keep) {
  const Font& font = st.legend;
  const double w = text_width(text, font), cap = cap_height(font), m = 0.35 * st.gap;
  const double off = 0.8 * st.gap;
  double x0 = side == LabelSide::centre ? at.x - 0.5 * w
              : side == LabelSide::left ? at.x - off - w
                                        : at.x + off;
  if (side == LabelSide::right && x0 + w + m > keep.x1) x0 = at.x - off - w;  // flip
  x0 = std::clamp(x0, keep.x0 + m, std::max(keep.x0 + m, keep.x1 - m - w));
  const double ym =
      std::clamp(at.y, keep.y0 + m + cap, std::max(keep.y0 + m + cap, keep.y1 - m - cap));
  return {x0, ym, {x0 - m, ym - 0.5 * cap - m, x0 + w + m, ym + 0.5 * cap + descent(font) + m}};
}

void draw_label(Canvas& c, const Style& st, const std::string& text, Pixel at, LabelSide side,
                bool boxed, Rgb color, const Rect& keep) {
  if (text.empty() || !std::isfinite(at.x) || !std::isfinite(at.y)) return;
  const PlacedLabel p = place_label(st, text, at, side, keep);
  if (boxed) {
    c.unclip();
    c.fill_rect(p.box, colors::white, 0.8);
  }
  c.text(text, {p.x0, p.ym}, HAlign::left, VAlign::middle, st.legend, color);
}

LabelSpot least_covered(const Style& st, const std::string& text,
                        const std::vector<LabelSpot>& candidates, const Rect& keep,
                        const std::vector<Pixel>& samples) {
  LabelSpot best = candidates.front();
  std::size_t best_count = static_cast<std::size_t>(-1);
  for (const LabelSpot& c : candidates) {
    const Rect box = place_label(st, text, c.at, c.side, keep).box;
    std::size_t n = 0;
    for (const Pixel& s : samples) n += box.contains(s) ? 1 : 0;
    if (n < best_count) {
      best_count = n;
      best = c;
    }
  }
  return best;
}

}  // namespace demdfn::plot::detail
