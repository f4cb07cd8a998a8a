// Plain image containers of the raster module (no OpenCV types, so that any part of demdfn
// can use them: imaging/ for pictures, inversion/ for binarised maps). A Raster is an image as read
// from a file (8 or 16 bit, grey or colour, with or without alpha); an Image8 is one 8-bit channel:
// a grey picture or a 0/1 mask. Pixel (c, r) is column c (x to the right) and row r (y downwards)
// and covers the square [c, c + 1] x [r, r + 1] of pixel coordinates; its centre is (c + 0.5, r +
// 0.5).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace demdfn {

struct Raster {
  int width = 0;
  int height = 0;
  int channels = 1;                    // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA
  int bit_depth = 8;                   // 8 or 16 (samples of 8-bit images lie in 0..255)
  std::vector<std::uint16_t> samples;  // row-major, channels interleaved (R, G, B, A order)
  std::string source;                  // file name or description, for messages
  // True when the file stores "white is zero" (TIFF photometric interpretation 0) and the
  // samples were inverted so that 0 is black, as a viewer shows the image.
  bool white_is_zero = false;

  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * height; }
  bool has_alpha() const { return channels == 2 || channels == 4; }
  int max_value() const { return bit_depth == 16 ? 65535 : 255; }
  std::uint16_t sample(int c, int r, int channel) const {
    return samples[(static_cast<std::size_t>(r) * width + c) * channels + channel];
  }
};

struct Image8 {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major

  Image8() = default;
  Image8(int w, int h, std::uint8_t value = 0)
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * h, value) {}

  std::size_t pixel_count() const { return pixels.size(); }
  bool empty() const { return pixels.empty(); }
  bool inside(int c, int r) const { return c >= 0 && r >= 0 && c < width && r < height; }
  std::uint8_t& at(int c, int r) { return pixels[static_cast<std::size_t>(r) * width + c]; }
  std::uint8_t at(int c, int r) const { return pixels[static_cast<std::size_t>(r) * width + c]; }
  // Value at (c, r), or `outside` beyond the border.
  std::uint8_t get(int c, int r, std::uint8_t outside = 0) const {
    return inside(c, r) ? at(c, r) : outside;
  }
  std::size_t count_nonzero() const;
};

// An 8-bit RGB picture (R, G, B interleaved), used for the pictures of each pipeline stage.
struct ImageRgb {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, R G B

  ImageRgb() = default;
  ImageRgb(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 3, 0) {}
};

}  // namespace demdfn
