#include "plot/detail/legend.hpp"

#include <algorithm>
#include <cmath>

#include "plot/colormap.hpp"

namespace demdfn::plot::detail {

namespace {
constexpr Rgb kBorder{204, 204, 204};
}

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, const Style& st, bool in_rows,
                           double max_width) {
  LegendLayout L;
  L.boxed = !in_rows;
  if (entries.empty()) return L;
  const double lh = line_height(st.legend);
  double marker = 0;
  for (const auto& e : entries) marker = std::max(marker, e.marker_size + 2.0);
  L.row_height = std::max(lh, marker) + 0.5 * st.gap;
  L.sample_width = 2.4 * lh;
  const double pad = L.boxed ? 0.9 * st.gap : 0.0;
  const double inner = st.gap;          // sample -> text
  const double between = 2.2 * st.gap;  // column -> column in rows
  std::vector<double> widths;
  for (const auto& e : entries)
    widths.push_back(L.sample_width + inner + text_width(e.text, st.legend));
  const double widest = *std::max_element(widths.begin(), widths.end());
  if (!in_rows) {
    for (std::size_t k = 0; k < entries.size(); ++k)
      L.items.push_back({pad, pad + static_cast<double>(k) * L.row_height});
    L.w = widest + 2 * pad;
    L.h = static_cast<double>(entries.size()) * L.row_height + 2 * pad;
    return L;
  }
  // Rows: one line if everything fits, otherwise a grid of equal columns, filled row by row.
  double total = 0;
  for (double w : widths) total += w;
  total += between * static_cast<double>(entries.size() - 1);
  if (total <= max_width) {
    double x = 0;
    for (double w : widths) {
      L.items.push_back({x, 0});
      x += w + between;
    }
    L.w = total;
    L.h = L.row_height;
    return L;
  }
  const auto columns = static_cast<std::size_t>(
      std::max(1.0, std::floor((max_width + between) / (widest + between))));
  const std::size_t rows = (entries.size() + columns - 1) / columns;
  const std::size_t used = std::min(columns, (entries.size() + rows - 1) / rows);  // balanced
  for (std::size_t k = 0; k < entries.size(); ++k)
    L.items.push_back({static_cast<double>(k % used) * (widest + between),
                       static_cast<double>(k / used) * L.row_height});
  L.w = static_cast<double>(used) * (widest + between) - between;
  L.h = static_cast<double>((entries.size() + used - 1) / used) * L.row_height;
  return L;
}

Pixel place_inside(const Frame& f, const LegendLayout& L, LegendPlace place,
                   const std::vector<Pixel>& samples) {
  const double m = f.style.gap;
  const Rect& p = f.plot;
  const Pixel upper_right{p.x1 - m - L.w, p.y0 + m}, upper_left{p.x0 + m, p.y0 + m},
      lower_left{p.x0 + m, p.y1 - m - L.h}, lower_right{p.x1 - m - L.w, p.y1 - m - L.h};
  switch (place) {
    case LegendPlace::upper_right:
      return upper_right;
    case LegendPlace::upper_left:
      return upper_left;
    case LegendPlace::lower_left:
      return lower_left;
    case LegendPlace::lower_right:
      return lower_right;
    default:
      break;
  }
  const double cx = 0.5 * (p.x0 + p.x1 - L.w), cy = 0.5 * (p.y0 + p.y1 - L.h);
  const Pixel candidates[] = {upper_right,          upper_left,           lower_left,
                              lower_right,          {p.x1 - m - L.w, cy}, {p.x0 + m, cy},
                              {cx, p.y1 - m - L.h}, {cx, p.y0 + m}};
  Pixel best = upper_right;
  std::size_t best_count = static_cast<std::size_t>(-1);
  for (const Pixel& c : candidates) {
    const std::size_t n = covered_samples(f, L, c, samples);
    if (n < best_count) {
      best_count = n;
      best = c;
    }
  }
  return best;
}

std::size_t covered_samples(const Frame& f, const LegendLayout& L, Pixel o,
                            const std::vector<Pixel>& samples) {
  const double m = f.style.gap;
  const Rect box{o.x - m, o.y - m, o.x + L.w + m, o.y + L.h + m};
  std::size_t n = 0;
  for (const Pixel& s : samples) n += box.contains(s) ? 1 : 0;
  return n;
}

bool legend_inside(LegendPlace place) {
  return place == LegendPlace::best || place == LegendPlace::upper_right ||
         place == LegendPlace::upper_left || place == LegendPlace::lower_left ||
         place == LegendPlace::lower_right;
}

LegendLayout plan_legend(const std::vector<LegendEntry>& entries, LegendPlace place,
                         const Style& st, int width, FrameRequest& rq) {
  if (entries.empty() || place == LegendPlace::none) return {};
  const LegendLayout L =
      layout_legend(entries, st, place == LegendPlace::below, width - 2 * st.pad);
  if (place == LegendPlace::outside_right) rq.right_reserve += L.w + 1.5 * st.gap;
  if (place == LegendPlace::below) rq.bottom_reserve += L.h + st.gap;
  return L;
}

Pixel legend_origin(const Frame& f, const LegendLayout& L, LegendPlace place, double right_offset,
                    const std::vector<Pixel>& samples) {
  const Style& st = f.style;
  if (place == LegendPlace::outside_right)
    return {f.plot.x1 + right_offset + 1.5 * st.gap, f.plot.y0};
  if (place == LegendPlace::below) {
    // Centred under the plot, but never past the picture's edges.
    const double x = 0.5 * (f.plot.x0 + f.plot.x1 - L.w);
    return {std::clamp(x, st.pad, std::max(st.pad, f.width - st.pad - L.w)), f.below_axis + st.gap};
  }
  return place_inside(f, L, place, samples);
}

void draw_legend(Canvas& c, const std::vector<LegendEntry>& entries, const Style& st,
                 const LegendLayout& L, Pixel o) {
  if (entries.empty()) return;
  c.unclip();
  if (L.boxed) {
    const Rect box{o.x, o.y, o.x + L.w, o.y + L.h};
    c.fill_rect(box, colors::white, 0.88);
    c.rect_outline(box, kBorder, 1.0);
  }
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const LegendEntry& e = entries[k];
    const double x0 = o.x + L.items[k].x, x1 = x0 + L.sample_width;
    const double ym = o.y + L.items[k].y + 0.5 * L.row_height;
    const Pixel mid{0.5 * (x0 + x1), ym};
    // A colour that would vanish on white (white window outlines, say) gets a grey halo.
    const bool light = lightness(e.color) > 92.0;
    const Rgb edge = light ? colors::reference : colors::white;
    if (light && e.kind == LegendEntry::Kind::ring)
      c.circle(mid, 0.45 * line_height(st.legend), colors::reference, e.width + 2.0);
    if (light && (e.kind == LegendEntry::Kind::line || e.kind == LegendEntry::Kind::line_marker))
      c.polyline({{x0, ym}, {x1, ym}}, colors::reference, e.width + 2.0, e.dashed);
    switch (e.kind) {
      case LegendEntry::Kind::line:
      case LegendEntry::Kind::line_marker:
        c.polyline({{x0, ym}, {x1, ym}}, e.color, e.width, e.dashed);
        if (e.kind == LegendEntry::Kind::line_marker)
          c.marker(e.marker, mid, e.marker_size, e.color, edge, 1.0);
        break;
      case LegendEntry::Kind::marker:
        c.marker(e.marker, mid, e.marker_size, e.color, edge, 1.0);
        break;
      case LegendEntry::Kind::patch: {
        const double h = 0.5 * line_height(st.legend);
        const Rect r{x0 + 0.2 * L.sample_width, ym - h, x1 - 0.2 * L.sample_width, ym + h};
        c.fill_rect(r, e.color);
        c.rect_outline(r, kBorder, 1.0);
        break;
      }
      case LegendEntry::Kind::ring:
        c.circle(mid, 0.45 * line_height(st.legend), e.color, e.width);
        break;
    }
    c.text(e.text, {x1 + st.gap, ym}, HAlign::left, VAlign::middle, st.legend, colors::text);
  }
}

void sample_segment(Pixel a, Pixel b, std::vector<Pixel>& out, double spacing) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
    return;
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::min(4000, static_cast<int>(len / spacing) + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
}

}  // namespace demdfn::plot::detail
