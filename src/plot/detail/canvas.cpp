#include "plot/detail/canvas.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <utility>

#include "core/error.hpp"
#include "plot/detail/png_file.hpp"

namespace demdfn::plot::detail {

namespace {

constexpr int kFace = cv::FONT_HERSHEY_DUPLEX;
constexpr int kShift = 4;  // OpenCV fixed-point bits: 1/16 pixel
constexpr double kOne = 1 << kShift;

cv::Scalar bgr(Rgb c) {
  return {double(c.b), double(c.g), double(c.r)};
}
int stroke(double width) {
  return std::max(1, static_cast<int>(std::lround(width)));
}
bool finite(Pixel p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// Liang-Barsky: clips a-b to r in place; false when nothing is left. Keeps OpenCV's integer
// coordinates small for points far outside the picture.
bool clip_segment(Pixel& a, Pixel& b, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  const Pixel a0 = a;
  a = {a0.x + t0 * dx, a0.y + t0 * dy};
  b = {a0.x + t1 * dx, a0.y + t1 * dy};
  return true;
}

struct Spelling {
  char32_t code;
  const char* ascii;
};
constexpr Spelling kSpellings[] = {
    {U'\u00b0', " deg"},   {U'\u00b2', "^2"},    {U'\u00b3', "^3"},    {U'\u00b5', "u"},
    {U'\u00b7', "."},      {U'\u00b1', "+/-"},   {U'\u00d7', "x"},     {U'\u2212', "-"},
    {U'\u2013', "-"},      {U'\u2014', "--"},    {U'\u2018', "'"},     {U'\u2019', "'"},
    {U'\u201c', "\""},     {U'\u201d', "\""},    {U'\u2264', "<="},    {U'\u2265', ">="},
    {U'\u2248', "~"},      {U'\u0394', "Delta"}, {U'\u03b1', "alpha"}, {U'\u03b2', "beta"},
    {U'\u03b3', "gamma"},  {U'\u03b4', "delta"}, {U'\u03b5', "eps"},   {U'\u03b8', "theta"},
    {U'\u03bb', "lambda"}, {U'\u03bc', "u"},     {U'\u03bd', "nu"},    {U'\u03c0', "pi"},
    {U'\u03c1', "rho"},    {U'\u03c3', "sigma"}, {U'\u03c4', "tau"},   {U'\u03c6', "phi"},
    {U'\u03c9', "omega"},
};

}  // namespace

std::string ascii_text(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : ' ';
      ++i;
      continue;
    }
    int extra = c >= 0xf0 ? 3 : c >= 0xe0 ? 2 : c >= 0xc0 ? 1 : 0;
    char32_t code = c & (0x3f >> extra);
    std::size_t j = i + 1;
    for (; extra > 0 && j < s.size() && (static_cast<unsigned char>(s[j]) & 0xc0) == 0x80;
         ++j, --extra)
      code = (code << 6) | (static_cast<unsigned char>(s[j]) & 0x3f);
    i = std::max(j, i + 1);
    if (code >= U'\u2080' && code <= U'\u2089') {  // subscript digits
      out += '_';
      out += static_cast<char>('0' + (code - U'\u2080'));
      continue;
    }
    const char* spelled = "?";
    for (const auto& sp : kSpellings)
      if (sp.code == code) spelled = sp.ascii;
    out += spelled;
  }
  return out;
}

double text_width(const std::string& text, const Font& font) {
  int base = 0;
  return cv::getTextSize(ascii_text(text), kFace, font.scale, font.thickness, &base).width;
}

double cap_height(const Font& font) {
  int base = 0;
  return cv::getTextSize("A", kFace, font.scale, font.thickness, &base).height;
}

double descent(const Font& font) {
  int base = 0;
  cv::getTextSize("A", kFace, font.scale, font.thickness, &base);
  return base;
}

Canvas::Canvas(int width, int height, Rgb background)
    : img_(height, width, CV_8UC3, bgr(background)), clip_(0, 0, width, height) {}

void Canvas::clip_to(const Rect& r) {
  const int x0 = static_cast<int>(std::floor(r.x0)), y0 = static_cast<int>(std::floor(r.y0));
  const int x1 = static_cast<int>(std::ceil(r.x1)), y1 = static_cast<int>(std::ceil(r.y1));
  clip_ = cv::Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)) &
          cv::Rect(0, 0, img_.cols, img_.rows);
}

void Canvas::unclip() {
  clip_ = cv::Rect(0, 0, img_.cols, img_.rows);
}

cv::Mat Canvas::target() {
  return img_(clip_);
}

cv::Point Canvas::to_cv(Pixel p) const {
  // OpenCV puts integer coordinates at pixel centres; ours are at pixel corners.
  return {static_cast<int>(std::lround((p.x - 0.5 - clip_.x) * kOne)),
          static_cast<int>(std::lround((p.y - 0.5 - clip_.y) * kOne))};
}

void Canvas::fill_pixels(int x0, int y0, int x1, int y1, Rgb c) {
  const cv::Rect r = cv::Rect(x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)) & clip_;
  if (r.area() > 0) img_(r).setTo(bgr(c));
}

void Canvas::set_pixel(int x, int y, Rgb c) {
  if (clip_.contains({x, y})) img_.at<cv::Vec3b>(y, x) = cv::Vec3b(c.b, c.g, c.r);
}

void Canvas::fill_rect(const Rect& r, Rgb c, double alpha) {
  const cv::Rect box =
      cv::Rect(static_cast<int>(std::lround(r.x0)), static_cast<int>(std::lround(r.y0)),
               static_cast<int>(std::lround(r.w())), static_cast<int>(std::lround(r.h()))) &
      clip_;
  if (box.area() <= 0) return;
  cv::Mat roi = img_(box);
  if (alpha >= 1.0) {
    roi.setTo(bgr(c));
    return;
  }
  cv::Mat solid(roi.size(), roi.type(), bgr(c));
  cv::addWeighted(solid, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void Canvas::rect_outline(const Rect& r, Rgb c, double width) {
  polyline({{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}, c, width, false, true);
}

void Canvas::line(Pixel a, Pixel b, Rgb c, double width) {
  if (!finite(a) || !finite(b)) return;
  const double m = 4.0 * width + 8.0;
  const Rect bounds{clip_.x - m, clip_.y - m, clip_.x + clip_.width + m,
                    clip_.y + clip_.height + m};
  if (!clip_segment(a, b, bounds)) return;
  cv::Mat t = target();
  cv::line(t, to_cv(a), to_cv(b), bgr(c), stroke(width), cv::LINE_AA, kShift);
}

void Canvas::polyline(const std::vector<Pixel>& pts, Rgb c, double width, bool dashed,
                      bool closed) {
  const std::size_t n = pts.size();
  const std::size_t segments = closed && n > 2 ? n : (n > 0 ? n - 1 : 0);
  const double on = std::max(6.0, 4.0 * width), off = std::max(4.0, 2.5 * width);
  double phase = 0.0;  // distance into the current dash period
  for (std::size_t k = 0; k < segments; ++k) {
    const Pixel a = pts[k], b = pts[(k + 1) % n];
    if (!finite(a) || !finite(b)) {
      phase = 0.0;
      continue;
    }
    if (!dashed) {
      line(a, b, c, width);
      continue;
    }
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double s = 0.0;
    while (s < len) {
      const bool drawing = phase < on;
      const double run = std::min(len - s, (drawing ? on : on + off) - phase);
      if (drawing) {
        const double t0 = s / len, t1 = (s + run) / len;
        line({a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y)},
             {a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y)}, c, width);
      }
      s += run;
      phase = std::fmod(phase + run, on + off);
    }
  }
}

void Canvas::circle(Pixel centre, double radius, Rgb c, double width) {
  if (!finite(centre) || !(radius > 0)) return;
  cv::Mat t = target();
  cv::circle(t, to_cv(centre), static_cast<int>(std::lround(radius * kOne)), bgr(c), stroke(width),
             cv::LINE_AA, kShift);
}

void Canvas::disk(Pixel centre, double radius, Rgb c) {
  if (!finite(centre) || !(radius > 0)) return;
  cv::Mat t = target();
  cv::circle(t, to_cv(centre), static_cast<int>(std::lround(std::max(radius, 0.5) * kOne)), bgr(c),
             cv::FILLED, cv::LINE_AA, kShift);
}

void Canvas::polygon(const std::vector<Pixel>& pts, Rgb c) {
  std::vector<cv::Point> p;
  p.reserve(pts.size());
  for (const Pixel& q : pts) {
    if (!finite(q)) return;
    p.push_back(to_cv(q));
  }
  cv::Mat t = target();
  cv::fillConvexPoly(t, p, bgr(c), cv::LINE_AA, kShift);
}

void Canvas::translucent_polygons(const std::vector<std::vector<Pixel>>& polygons, Rgb c,
                                  double alpha) {
  cv::Mat t = target();
  cv::Mat filled = t.clone();
  for (const std::vector<Pixel>& pts : polygons) {
    std::vector<cv::Point> p;
    for (const Pixel& q : pts)
      if (finite(q)) p.push_back(to_cv(q));
    if (p.size() == pts.size() && p.size() >= 3)
      cv::fillConvexPoly(filled, p, bgr(c), cv::LINE_AA, kShift);
  }
  cv::addWeighted(filled, alpha, t, 1.0 - alpha, 0.0, t);
}

void Canvas::marker(Marker m, Pixel at, double size, Rgb fill, Rgb edge, double edge_width) {
  if (!finite(at)) return;
  const double h = 0.5 * size;
  auto shape = [&](double grow, Rgb c) {
    const double s = h + grow;
    switch (m) {
      case Marker::circle:
        disk(at, s, c);
        break;
      case Marker::square:
        polygon({{at.x - 0.9 * s, at.y - 0.9 * s},
                 {at.x + 0.9 * s, at.y - 0.9 * s},
                 {at.x + 0.9 * s, at.y + 0.9 * s},
                 {at.x - 0.9 * s, at.y + 0.9 * s}},
                c);
        break;
      case Marker::diamond:
        polygon({{at.x, at.y - 1.2 * s},
                 {at.x + 1.2 * s, at.y},
                 {at.x, at.y + 1.2 * s},
                 {at.x - 1.2 * s, at.y}},
                c);
        break;
      case Marker::triangle:
        polygon({{at.x, at.y - 1.25 * s},
                 {at.x + 1.1 * s, at.y + 0.75 * s},
                 {at.x - 1.1 * s, at.y + 0.75 * s}},
                c);
        break;
      case Marker::cross:
      case Marker::plus: {
        const double w = std::max(1.5, 0.3 * size) + 2.0 * grow;
        const double r = (m == Marker::cross ? 0.8 : 1.1) * (h + grow);
        if (m == Marker::cross) {
          line({at.x - r, at.y - r}, {at.x + r, at.y + r}, c, w);
          line({at.x - r, at.y + r}, {at.x + r, at.y - r}, c, w);
        } else {
          line({at.x - r, at.y}, {at.x + r, at.y}, c, w);
          line({at.x, at.y - r}, {at.x, at.y + r}, c, w);
        }
        break;
      }
    }
  };
  if (edge_width > 0) shape(edge_width, edge);
  shape(0.0, fill);
}

void Canvas::text(const std::string& s, Pixel at, HAlign h, VAlign v, const Font& font, Rgb c) {
  const std::string t = ascii_text(s);
  if (t.empty()) return;
  const double w = text_width(t, font);
  double x = at.x;
  if (h == HAlign::centre) x -= 0.5 * w;
  if (h == HAlign::right) x -= w;
  double y = at.y;  // baseline
  if (v == VAlign::top) y += cap_height(font);
  if (v == VAlign::middle) y += 0.5 * cap_height(font);
  if (v == VAlign::bottom) y -= descent(font);
  cv::Mat tg = target();
  cv::putText(
      tg, t,
      {static_cast<int>(std::lround(x)) - clip_.x, static_cast<int>(std::lround(y)) - clip_.y},
      kFace, font.scale, bgr(c), font.thickness, cv::LINE_AA);
}

void Canvas::text_vertical(const std::string& s, Pixel centre, const Font& font, Rgb c) {
  const std::string t = ascii_text(s);
  if (t.empty()) return;
  const int margin = 2 + font.thickness;
  const int w = static_cast<int>(std::ceil(text_width(t, font))) + 2 * margin;
  const int asc = static_cast<int>(std::ceil(cap_height(font)));
  const int h = asc + static_cast<int>(std::ceil(descent(font))) + 2 * margin;
  cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
  cv::putText(mask, t, {margin, margin + asc}, kFace, font.scale, cv::Scalar(255), font.thickness,
              cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(mask, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  blend_mask(turned, static_cast<int>(std::lround(centre.x - 0.5 * turned.cols)),
             static_cast<int>(std::lround(centre.y - 0.5 * turned.rows)), c);
}

void Canvas::blend_mask(const cv::Mat& mask, int x, int y, Rgb c) {
  for (int r = 0; r < mask.rows; ++r) {
    for (int q = 0; q < mask.cols; ++q) {
      const int a = mask.at<std::uint8_t>(r, q);
      if (a == 0 || !clip_.contains({x + q, y + r})) continue;
      cv::Vec3b& p = img_.at<cv::Vec3b>(y + r, x + q);
      auto mix = [a](std::uint8_t under, std::uint8_t over) {
        return static_cast<std::uint8_t>((under * (255 - a) + over * a + 127) / 255);
      };
      p = cv::Vec3b(mix(p[0], c.b), mix(p[1], c.g), mix(p[2], c.r));
    }
  }
}

namespace {

// Writes a BGR picture to `path` (plot/detail/png_file.hpp); errors name the file.
void write_png(const cv::Mat& picture, const std::string& path) {
  write_png_file({picture.data, picture.cols, picture.rows, 3, picture.step[0]}, path);
}

}  // namespace

void Canvas::save_png(const std::string& path) const {
  write_png(img_, path);
}

void save_png_row(const std::vector<std::string>& pictures, const std::string& path, int gap) {
  std::vector<cv::Mat> images;
  int width = 0, height = 0;
  for (const std::string& p : pictures) {
    cv::Mat m = cv::imread(p, cv::IMREAD_COLOR);
    if (m.empty()) throw Error(fmt::format("cannot read picture '{}'", p));
    width += m.cols + (images.empty() ? 0 : gap);
    height = std::max(height, m.rows);
    images.push_back(std::move(m));
  }
  cv::Mat row(height, std::max(width, 1), CV_8UC3, cv::Scalar(255, 255, 255));
  int x = 0;
  for (const cv::Mat& m : images) {
    m.copyTo(row(cv::Rect(x, 0, m.cols, m.rows)));
    x += m.cols + gap;
  }
  write_png(row, path);
}

}  // namespace demdfn::plot::detail
