// Stage pictures of the image pipeline (see stage_pictures.hpp).
#include "imaging/stage_pictures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "imaging/image_reader.hpp"
#include "imaging/opencv_bridge.hpp"

namespace demdfn {

using imaging_detail::as_mat;

namespace {

void put(ImageRgb& img, std::size_t i, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  img.pixels[3 * i] = r;
  img.pixels[3 * i + 1] = g;
  img.pixels[3 * i + 2] = b;
}

// Distinct colours for traces (RGB).
constexpr std::array<std::array<int, 3>, 10> kPalette = {{{230, 25, 75},
                                                          {60, 180, 75},
                                                          {0, 130, 200},
                                                          {245, 130, 48},
                                                          {145, 30, 180},
                                                          {70, 240, 240},
                                                          {240, 50, 230},
                                                          {210, 245, 60},
                                                          {0, 128, 128},
                                                          {170, 110, 40}}};

}  // namespace

ImageRgb draw_mask_picture(const Image8& mask) {
  ImageRgb out(mask.width, mask.height);
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
    const std::uint8_t v = mask.pixels[i] ? 0 : 255;
    put(out, i, v, v, v);
  }
  return out;
}

ImageRgb draw_cleaning_picture(const Image8& binary, const Image8& cleaned) {
  ImageRgb out(cleaned.width, cleaned.height);
  for (std::size_t i = 0; i < cleaned.pixels.size(); ++i) {
    const bool before = binary.pixels[i] != 0, after = cleaned.pixels[i] != 0;
    if (before && after)
      put(out, i, 0, 0, 0);
    else if (before)
      put(out, i, 255, 160, 160);
    else if (after)
      put(out, i, 40, 90, 255);
    else
      put(out, i, 255, 255, 255);
  }
  return out;
}

ImageRgb draw_skeleton_picture(const Image8& cleaned, const Image8& skeleton) {
  ImageRgb out(skeleton.width, skeleton.height);
  for (std::size_t i = 0; i < skeleton.pixels.size(); ++i) {
    if (skeleton.pixels[i])
      put(out, i, 0, 0, 0);
    else if (cleaned.pixels[i])
      put(out, i, 200, 200, 200);
    else
      put(out, i, 255, 255, 255);
  }
  return out;
}

ImageRgb draw_traces_picture(const Raster& original, const ImageDfnResult& result) {
  const int w = original.width, h = original.height;
  const int zoom = std::clamp((1000 + std::max(w, h) - 1) / std::max(w, h), 1, 4);
  // Faded original as 8-bit RGB.
  cv::Mat base(h, w, CV_8UC3);
  const double full = original.max_value();
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      cv::Vec3b& px = base.at<cv::Vec3b>(r, c);
      for (int k = 0; k < 3; ++k) {
        const int ch = original.channels >= 3 ? k : 0;
        const double v = original.sample(c, r, ch) / full * 255.0;
        px[2 - k] = static_cast<std::uint8_t>(std::lround(0.55 * v + 0.45 * 255.0));  // BGR
      }
    }
  cv::Mat big;
  cv::resize(base, big, cv::Size(w * zoom, h * zoom), 0, 0, cv::INTER_NEAREST);
  const int shift = 4;  // sub-pixel precision of the drawing calls
  const double unit = zoom * (1 << shift);
  auto pt = [&](Vec2 p) {
    return cv::Point(static_cast<int>(std::lround(p.x * unit)),
                     static_cast<int>(std::lround(p.y * unit)));
  };
  const int thick = std::max(1, zoom);
  const ImageRegion& region = result.region;
  if (region.kind == ImageRegion::Kind::rectangle)
    cv::rectangle(big, pt({region.x0, region.y0}), pt({region.x1, region.y1}),
                  cv::Scalar(200, 80, 0), thick, cv::LINE_AA, shift);
  if (region.kind == ImageRegion::Kind::disc)
    cv::circle(big, pt({region.cx, region.cy}), static_cast<int>(std::lround(region.r * unit)),
               cv::Scalar(200, 80, 0), thick, cv::LINE_AA, shift);
  for (std::size_t t = 0; t < result.traces_px.size(); ++t) {
    const auto& c = kPalette[t % kPalette.size()];
    const cv::Scalar colour(c[2], c[1], c[0]);
    const auto& pts = result.traces_px[t];
    for (std::size_t k = 1; k < pts.size(); ++k)
      cv::line(big, pt(pts[k - 1]), pt(pts[k]), colour, thick + 1, cv::LINE_AA, shift);
    for (const Vec2& p : pts)  // vertices of the simplified trace
      cv::circle(big, pt(p), static_cast<int>(unit * 0.6), colour, -1, cv::LINE_AA, shift);
  }
  for (const ImageNodeInfo& n : result.report.nodes) {
    const int radius = static_cast<int>(unit * (n.degree >= 3 ? 3.0 : 1.5));
    cv::Scalar fill(40, 40, 40);
    if (n.degree == 3) fill = cv::Scalar(0, 230, 255);
    if (n.degree >= 4) fill = cv::Scalar(255, 0, 255);
    if (n.degree == 2) continue;
    cv::circle(big, pt(n.pixel), radius, fill, -1, cv::LINE_AA, shift);
    if (n.degree >= 3)
      cv::circle(big, pt(n.pixel), radius, cv::Scalar(0, 0, 0), 1, cv::LINE_AA, shift);
  }
  ImageRgb out(big.cols, big.rows);
  cv::Mat view = as_mat(out);
  cv::cvtColor(big, view, cv::COLOR_BGR2RGB);
  return out;
}

std::vector<std::string> write_stage_pictures(const Raster& original, const ImageDfnResult& result,
                                              const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> written;
  auto path = [&](const std::string& name) {
    written.push_back(name);
    return (fs::path(dir) / name).string();
  };
  const ImageStages& s = result.stages;
  if (!s.grey.empty()) write_png(s.grey, path("01-grey.png"));
  if (!s.corrected.empty()) write_png(s.corrected, path("02-corrected.png"));
  if (!s.binary.empty()) write_png(draw_mask_picture(s.binary), path("03-binary.png"));
  if (!s.cleaned.empty() && !s.binary.empty())
    write_png(draw_cleaning_picture(s.binary, s.cleaned), path("04-cleaned.png"));
  if (!s.skeleton.empty() && !s.cleaned.empty())
    write_png(draw_skeleton_picture(s.cleaned, s.skeleton), path("05-skeleton.png"));
  write_png(draw_traces_picture(original, result), path(kTracesPictureName));
  return written;
}

}  // namespace demdfn
