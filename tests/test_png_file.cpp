// The figures' PNG writer (plot/detail/png_file.hpp): what it writes reads back with OpenCV's
// decoder pixel for pixel, grey and colour, with row padding; bad pictures and unwritable paths
// give an error naming the file and leave no file behind.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "plot/detail/png_file.hpp"

namespace fs = std::filesystem;
using namespace demdfn;

namespace {

fs::path output_dir() {
  const fs::path dir = fs::path(DEMDFN_TEST_OUTPUT) / "png_file";
  fs::create_directories(dir);
  return dir;
}

// Random pixels (the worst case for deflate) in rows `padding` bytes longer than needed.
std::vector<std::uint8_t> random_rows(int width, int height, int channels, int padding,
                                      unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width * channels + padding) * height);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() & 0xFF);
  return bytes;
}

void expect_reads_back(int width, int height, int channels, int padding) {
  const auto bytes = random_rows(width, height, channels, padding, 7u + width + 13u * height);
  const std::size_t stride = static_cast<std::size_t>(width * channels + padding);
  const std::string path =
      (output_dir() / ("p" + std::to_string(width) + "x" + std::to_string(height) + "c" +
                       std::to_string(channels) + ".png"))
          .string();
  write_png_file({bytes.data(), width, height, channels, stride}, path);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(back.cols, width);
  ASSERT_EQ(back.rows, height);
  ASSERT_EQ(back.channels(), channels);
  ASSERT_EQ(back.depth(), CV_8U);
  int differing = 0;
  for (int r = 0; r < height; ++r)
    for (int q = 0; q < width * channels; ++q)
      differing += back.ptr<std::uint8_t>(r)[q] != bytes[r * stride + q];
  EXPECT_EQ(differing, 0) << path;
}

}  // namespace

TEST(PngFile, ColourAndGreyReadBackExactly) {
  for (int channels : {1, 3})
    for (auto [w, h, pad] : {std::tuple{1, 1, 0}, {7, 5, 3}, {640, 480, 0}, {1201, 3, 5}})
      expect_reads_back(w, h, channels, pad);
}

TEST(PngFile, ChannelOrderIsOpenCvs) {
  // A blue, green, red picture in OpenCV's order is read back by OpenCV in the same order, and
  // as RGB by any PNG reader: the file's first pixel is blue (R 0, G 0, B 255).
  cv::Mat m(2, 3, CV_8UC3, cv::Scalar(255, 0, 0));
  m.at<cv::Vec3b>(1, 2) = cv::Vec3b(0, 0, 255);
  const std::string path = (output_dir() / "order.png").string();
  write_png_file({m.data, m.cols, m.rows, 3, m.step[0]}, path);
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(back.at<cv::Vec3b>(1, 2), cv::Vec3b(0, 0, 255));
}

TEST(PngFile, BadPictureOrPathNamesTheFileAndLeavesNothing) {
  const std::vector<std::uint8_t> bytes(64, 0);
  const fs::path dir = output_dir();
  const auto expect_error = [](const PngPicture& p, const fs::path& path, const char* what) {
    try {
      write_png_file(p, path.string());
      ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path)) << path;
  };
  expect_error({bytes.data(), 4, 4, 2, 8}, dir / "two_channels.png", "grey or colour");
  expect_error({bytes.data(), 4, 4, 3, 4}, dir / "short_rows.png", "grey or colour");
  expect_error({nullptr, 4, 4, 3, 12}, dir / "no_pixels.png", "grey or colour");
  expect_error({bytes.data(), 0, 4, 1, 4}, dir / "empty.png", "grey or colour");
  expect_error({bytes.data(), 4, 4, 1, 4}, dir / "no_such_folder" / "x.png", "No such file");
}
