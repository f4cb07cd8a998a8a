// Grey conversion of a Raster (see grey_conversion.hpp).
#include "imaging/grey_conversion.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace demdfn {

const char* to_string(GreyMode mode) {
  switch (mode) {
    case GreyMode::luminance:
      return "luminance";
    case GreyMode::mean:
      return "mean";
    case GreyMode::red:
      return "red";
    case GreyMode::green:
      return "green";
    case GreyMode::blue:
      return "blue";
    case GreyMode::min_channel:
      return "min-channel";
    case GreyMode::max_channel:
      return "max-channel";
  }
  return "?";
}

GreyMode parse_grey_mode(const std::string& name) {
  for (GreyMode m : {GreyMode::luminance, GreyMode::mean, GreyMode::red, GreyMode::green,
                     GreyMode::blue, GreyMode::min_channel, GreyMode::max_channel})
    if (name == to_string(m)) return m;
  throw Error(
      fmt::format("grey mode '{}': expected luminance, mean, red, green, blue, "
                  "min-channel or max-channel",
                  name));
}

Image8 to_grey(const Raster& image, const GreyOptions& options, std::uint8_t alpha_background) {
  const std::size_t n = image.pixel_count();
  const int ch = image.channels;
  const double full = image.max_value();
  // Grey in the units of the samples (0..full), alpha composited.
  std::vector<float> grey(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint16_t* s = &image.samples[i * ch];
    double g = 0.0;
    if (ch <= 2) {
      g = s[0];
    } else {
      const double r = s[0], gr = s[1], b = s[2];
      switch (options.mode) {
        case GreyMode::luminance:
          g = 0.299 * r + 0.587 * gr + 0.114 * b;
          break;
        case GreyMode::mean:
          g = (r + gr + b) / 3.0;
          break;
        case GreyMode::red:
          g = r;
          break;
        case GreyMode::green:
          g = gr;
          break;
        case GreyMode::blue:
          g = b;
          break;
        case GreyMode::min_channel:
          g = std::min({r, gr, b});
          break;
        case GreyMode::max_channel:
          g = std::max({r, gr, b});
          break;
      }
    }
    if (image.has_alpha()) {
      const double a = s[ch - 1] / full;
      g = a * g + (1.0 - a) * (alpha_background / 255.0 * full);
    }
    grey[i] = static_cast<float>(g);
  }
  double lo = 0.0, hi = full;
  if (options.stretch && n > 0) {
    const auto [mn, mx] = std::minmax_element(grey.begin(), grey.end());
    if (*mx > *mn) {
      lo = *mn;
      hi = *mx;
    }
  }
  Image8 out(image.width, image.height);
  const double scale = 255.0 / (hi - lo);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::round((grey[i] - lo) * scale);
    out.pixels[i] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
  }
  return out;
}

}  // namespace demdfn
