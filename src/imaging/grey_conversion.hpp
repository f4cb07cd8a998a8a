// Step 1 of the image pipeline: a Raster (8/16-bit, grey or colour, with or without alpha)
// to one 8-bit grey channel.
//   mode      luminance (Rec. 601: 0.299 R + 0.587 G + 0.114 B, as OpenCV), mean of R, G, B,
//             one channel (red, green, blue), or the darkest / brightest channel of each pixel
//             (min_channel picks out dark fractures on coloured rock, max_channel bright ones);
//             a grey image ignores the mode;
//   16-bit    samples are scaled to 0..255 (v * 255 / 65535);
//   stretch   maps the image's darkest..brightest grey to 0..255 first (for 16-bit data that
//             uses a small part of the range, or faint scans);
//   alpha     is composited over `alpha_background` (the pipeline passes white when fractures
//             are dark and black when they are bright, so transparent areas are background).
#pragma once
#include <cstdint>
#include <string>

#include "raster/image.hpp"

namespace demdfn {

enum class GreyMode : std::uint8_t { luminance, mean, red, green, blue, min_channel, max_channel };
const char* to_string(GreyMode mode);
GreyMode parse_grey_mode(const std::string& name);  // throws demdfn::Error

struct GreyOptions {
  GreyMode mode = GreyMode::luminance;
  bool stretch = false;
};

Image8 to_grey(const Raster& image, const GreyOptions& options, std::uint8_t alpha_background);

}  // namespace demdfn
