// Internal to src/plot (included only by its .cpp files, never by a public header): the
// drawing surface, a thin layer over OpenCV that takes continuous pixel coordinates (see
// plot::Pixel), draws everything anti-aliased, measures text for layout and writes PNG.
#pragma once
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "plot/axes.hpp"
#include "plot/overlay.hpp"
#include "plot/palette.hpp"

namespace demdfn::plot::detail {

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
  bool contains(Pixel p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

// A Hershey font size: OpenCV font scale and stroke thickness.
struct Font {
  double scale = 0.6;
  int thickness = 1;
};

enum class HAlign { left, centre, right };
enum class VAlign { top, middle, baseline, bottom };  // top/middle: of the capitals

// Text is ASCII (Hershey fonts); common Greek letters and symbols are spelled out ("sigma",
// "deg", "^2"), anything else becomes '?'.
std::string ascii_text(std::string_view utf8);
double text_width(const std::string& text, const Font& font);
double cap_height(const Font& font);  // capitals above the baseline
double descent(const Font& font);     // below the baseline, for g, p, y
inline double line_height(const Font& font) {
  return cap_height(font) + descent(font);
}

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = colors::white);
  int width() const { return img_.cols; }
  int height() const { return img_.rows; }

  // Subsequent drawing is clipped to r (whole pixels covering it); unclip() lifts it.
  void clip_to(const Rect& r);
  void unclip();

  // Pixels [x0, x1) x [y0, y1) by index, no anti-aliasing (field cells).
  void fill_pixels(int x0, int y0, int x1, int y1, Rgb c);
  void set_pixel(int x, int y, Rgb c);
  void fill_rect(const Rect& r, Rgb c, double alpha = 1.0);
  void rect_outline(const Rect& r, Rgb c, double width);

  void line(Pixel a, Pixel b, Rgb c, double width);
  // NaN points break the line; dashes run on across vertices.
  void polyline(const std::vector<Pixel>& pts, Rgb c, double width, bool dashed = false,
                bool closed = false);
  void circle(Pixel centre, double radius, Rgb c, double width);
  void disk(Pixel centre, double radius, Rgb c);
  void polygon(const std::vector<Pixel>& pts, Rgb c);  // filled, convex
  // Convex polygons filled with c at opacity alpha, blended once (overlaps do not darken).
  void translucent_polygons(const std::vector<std::vector<Pixel>>& polygons, Rgb c, double alpha);
  void marker(Marker m, Pixel centre, double size, Rgb fill, Rgb edge, double edge_width);

  void text(const std::string& text, Pixel at, HAlign h, VAlign v, const Font& font, Rgb c);
  // Rotated a quarter turn counter-clockwise (reads bottom to top), centred on `centre`.
  void text_vertical(const std::string& text, Pixel centre, const Font& font, Rgb c);

  // Throws demdfn::Error naming the path when the file cannot be written.
  void save_png(const std::string& path) const;

 private:
  cv::Mat target();                // the image, or its clip region
  cv::Point to_cv(Pixel p) const;  // continuous coordinates -> OpenCV fixed point (shift 4)
  void blend_mask(const cv::Mat& mask, int x, int y, Rgb c);

  cv::Mat img_;
  cv::Rect clip_;
};

// Reads PNG pictures and writes them side by side (tops aligned, white below the shorter
// ones, a white gap between) as one PNG. Throws demdfn::Error naming an unreadable picture or
// the output that cannot be written.
void save_png_row(const std::vector<std::string>& pictures, const std::string& path, int gap);

}  // namespace demdfn::plot::detail
