// PNG files of drawn pictures (figures, maps, plots), written with libpng.
//
// Why not OpenCV's encoder: it offers either libpng's adaptive row filters with a chosen
// deflate level or, without a level, the SUB filter with run-length deflate. On figures (flat
// colours, lines, text) the adaptive filters were most of a study model's output time and the
// fast setting doubled the files; without row filters at deflate level 3 they are encoded
// several times faster at about the same size (docs/performance.md).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace demdfn {

// An 8-bit picture in memory: rows of width pixels of `channels` bytes (1: grey, 3: blue,
// green, red, as OpenCV keeps them), `stride` bytes apart.
struct PngPicture {
  const std::uint8_t* pixels = nullptr;
  int width = 0, height = 0, channels = 3;
  std::size_t stride = 0;
};

// Writes the picture to `path`; throws demdfn::Error naming the file when it cannot be
// written or the picture is not one of the forms above.
void write_png_file(const PngPicture& picture, const std::string& path);

}  // namespace demdfn
