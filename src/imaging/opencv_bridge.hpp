// Internal to src/imaging/*.cpp: views of demdfn's plain images as cv::Mat and back. This is
// the only header of demdfn that names OpenCV types; no public header may include it
// (OpenCV is a private dependency of demdfn_lib).
#pragma once
#include <opencv2/core.hpp>

#include "raster/image.hpp"

namespace demdfn::imaging_detail {

// A cv::Mat header sharing the pixels of `image` (no copy).
inline cv::Mat as_mat(Image8& image) {
  return cv::Mat(image.height, image.width, CV_8UC1, image.pixels.data());
}
inline cv::Mat as_mat(const Image8& image) {
  return cv::Mat(image.height, image.width, CV_8UC1,
                 const_cast<std::uint8_t*>(image.pixels.data()));
}
inline cv::Mat as_mat(ImageRgb& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, image.pixels.data());
}
inline cv::Mat as_mat(const ImageRgb& image) {
  return cv::Mat(image.height, image.width, CV_8UC3,
                 const_cast<std::uint8_t*>(image.pixels.data()));
}

// Copies a CV_8UC1 matrix into an Image8.
inline Image8 to_image8(const cv::Mat& m) {
  CV_Assert(m.type() == CV_8UC1);
  Image8 out(m.cols, m.rows);
  cv::Mat view = as_mat(out);
  m.copyTo(view);
  return out;
}

}  // namespace demdfn::imaging_detail
