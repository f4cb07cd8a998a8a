#include "imaging/ridge_filter.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.hpp"
#include "imaging/opencv_bridge.hpp"

namespace demdfn {

using imaging_detail::as_mat;

Image8 ridge_filter(const Image8& grey, double scale, FracturePolarity fractures) {
  if (!(scale > 0.0 && scale <= 100.0))
    throw Error(fmt::format("ridge filter scale {} px: expected > 0 and <= 100", scale));
  const bool dark = fractures == FracturePolarity::dark;
  cv::Mat g;
  as_mat(grey).convertTo(g, CV_32F);
  if (!dark) g = 255.0f - g;  // bright lines become dark ones
  cv::Mat strength = cv::Mat::zeros(g.size(), CV_32F);
  for (double s : {scale, scale * std::numbers::sqrt2, 2.0 * scale}) {
    cv::Mat b, dx, dy, dxx, dyy, dxy;
    cv::GaussianBlur(g, b, cv::Size(0, 0), s, s, cv::BORDER_REFLECT);
    // The 3 x 3 Sobel second derivatives are 4 times the derivatives (their smoothing sums to
    // 4), the first derivatives 8 times (a central difference of 2 px, smoothing 4).
    cv::Sobel(b, dx, CV_32F, 1, 0, 3, 1, 0, cv::BORDER_REFLECT);
    cv::Sobel(b, dy, CV_32F, 0, 1, 3, 1, 0, cv::BORDER_REFLECT);
    cv::Sobel(b, dxx, CV_32F, 2, 0, 3, 1, 0, cv::BORDER_REFLECT);
    cv::Sobel(b, dyy, CV_32F, 0, 2, 3, 1, 0, cv::BORDER_REFLECT);
    cv::Sobel(b, dxy, CV_32F, 1, 1, 3, 1, 0, cv::BORDER_REFLECT);
    const auto n2 = static_cast<float>(s * s / 4.0), n1 = static_cast<float>(s / 8.0);
    for (int r = 0; r < g.rows; ++r) {
      const float *a = dxx.ptr<float>(r), *c = dyy.ptr<float>(r), *x = dxy.ptr<float>(r);
      const float *gx = dx.ptr<float>(r), *gy = dy.ptr<float>(r);
      float* out = strength.ptr<float>(r);
      for (int q = 0; q < g.cols; ++q) {
        const float h = 0.5f * (a[q] + c[q]);
        const float d = std::sqrt(0.25f * (a[q] - c[q]) * (a[q] - c[q]) + x[q] * x[q]);
        const float l1 = h + d;
        const float edge = n1 * std::sqrt(gx[q] * gx[q] + gy[q] * gy[q]);
        out[q] = std::max(out[q], n2 * l1 - edge);
      }
    }
  }
  std::vector<float> lines;
  for (int r = 0; r < strength.rows; ++r)
    for (int q = 0; q < strength.cols; ++q)
      if (strength.at<float>(r, q) > 0.0f) lines.push_back(strength.at<float>(r, q));
  Image8 out(grey.width, grey.height, dark ? 255 : 0);
  if (lines.empty()) return out;
  const auto at =
      lines.begin() + static_cast<std::ptrdiff_t>(0.995 * static_cast<double>(lines.size() - 1));
  std::nth_element(lines.begin(), at, lines.end());
  const float top = std::max(*at, 1e-6f);
  for (int r = 0; r < strength.rows; ++r)
    for (int q = 0; q < strength.cols; ++q) {
      const float v = std::min(255.0f, 255.0f * strength.at<float>(r, q) / top);
      const auto level = static_cast<std::uint8_t>(std::lround(v));
      out.at(q, r) = dark ? static_cast<std::uint8_t>(255 - level) : level;
    }
  return out;
}

}  // namespace demdfn
