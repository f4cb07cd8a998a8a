// Closing, hole filling and small-component removal of a fracture mask (see mask_cleaning.hpp).
#include "imaging/mask_cleaning.hpp"

#include <fmt/core.h>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.hpp"
#include "imaging/image_reader.hpp"
#include "imaging/opencv_bridge.hpp"

namespace demdfn {

using imaging_detail::as_mat;

void validate(const CleanOptions& o) {
  if (o.close < 0 || o.close > 501)
    throw Error(fmt::format("closing kernel {} px: expected 0 (off) to 501", o.close));
  // Areas in pixels: up to the most pixels an image may have (image_reader.hpp).
  const auto most = static_cast<long long>(ImageLimits{}.max_pixels);
  if (o.fill_holes < 0 || o.fill_holes > most)
    throw Error(fmt::format("hole filling {} px: expected 0 (off) to {}", o.fill_holes, most));
  if (o.max_width < 0 || o.max_width > 501)
    throw Error(fmt::format("maximum width {} px: expected 0 (off) to 501", o.max_width));
  if (o.min_component < 0 || o.min_component > most)
    throw Error(
        fmt::format("minimum component {} px: expected 0 (off) to {}", o.min_component, most));
}

Image8 clean_mask(const Image8& mask, const CleanOptions& o, CleanReport* report) {
  validate(o);
  CleanReport rep;
  Image8 out = mask;
  cv::Mat m = as_mat(out);
  if (o.close > 1) {
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(o.close, o.close));
    // Pad with background so that closing does not glue fractures to the image border.
    cv::morphologyEx(m, m, cv::MORPH_CLOSE, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
                     cv::Scalar(0));
  }
  if (o.fill_holes > 0) {
    Image8 background(out.width, out.height);
    for (std::size_t i = 0; i < out.pixels.size(); ++i) background.pixels[i] = out.pixels[i] == 0;
    cv::Mat labels, stats, centroids;
    const int n =
        cv::connectedComponentsWithStats(as_mat(background), labels, stats, centroids, 4, CV_32S);
    std::vector<char> fill(n, 0);
    for (int k = 1; k < n; ++k) {
      const int x = stats.at<int>(k, cv::CC_STAT_LEFT), y = stats.at<int>(k, cv::CC_STAT_TOP);
      const int w = stats.at<int>(k, cv::CC_STAT_WIDTH), h = stats.at<int>(k, cv::CC_STAT_HEIGHT);
      const bool border = x == 0 || y == 0 || x + w == out.width || y + h == out.height;
      if (!border && stats.at<int>(k, cv::CC_STAT_AREA) < o.fill_holes) {
        fill[k] = 1;
        ++rep.holes_filled;
      }
    }
    for (int r = 0; r < out.height; ++r)
      for (int c = 0; c < out.width; ++c)
        if (fill[labels.at<int>(r, c)]) out.at(c, r) = 1;
  }
  if (o.max_width > 0) {
    const int d = o.max_width + 1 + (o.max_width % 2);  // odd, > max_width
    const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(d, d));
    cv::Mat thick;
    cv::morphologyEx(m, thick, cv::MORPH_OPEN, disc, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT,
                     cv::Scalar(0));
    cv::dilate(thick, thick, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    for (int r = 0; r < out.height; ++r)
      for (int c = 0; c < out.width; ++c)
        if (thick.at<std::uint8_t>(r, c) && out.at(c, r)) {
          out.at(c, r) = 0;
          ++rep.thick_pixels_removed;
        }
  }
  {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(m, labels, stats, centroids, 8, CV_32S);
    std::vector<char> keep(n, 1);
    for (int k = 1; k < n; ++k) {
      if (stats.at<int>(k, cv::CC_STAT_AREA) < o.min_component) {
        keep[k] = 0;
        ++rep.components_removed;
      } else {
        ++rep.components_kept;
      }
    }
    if (rep.components_removed > 0)
      for (int r = 0; r < out.height; ++r)
        for (int c = 0; c < out.width; ++c)
          if (!keep[labels.at<int>(r, c)]) out.at(c, r) = 0;
  }
  if (report) *report = rep;
  return out;
}

}  // namespace demdfn
