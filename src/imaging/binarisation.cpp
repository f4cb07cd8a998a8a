// Background correction and thresholds (see binarisation.hpp).
#include "imaging/binarisation.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "imaging/opencv_bridge.hpp"

namespace demdfn {

using imaging_detail::as_mat;

const char* to_string(ThresholdMethod method) {
  switch (method) {
    case ThresholdMethod::fixed:
      return "fixed";
    case ThresholdMethod::otsu:
      return "otsu";
    case ThresholdMethod::adaptive:
      return "adaptive";
  }
  return "?";
}

const char* to_string(FracturePolarity polarity) {
  return polarity == FracturePolarity::dark ? "dark" : "bright";
}

FracturePolarity parse_fracture_polarity(const std::string& name) {
  if (name == "dark") return FracturePolarity::dark;
  if (name == "bright") return FracturePolarity::bright;
  throw Error(fmt::format("fractures '{}': expected dark or bright", name));
}

void validate(const BinariseOptions& o) {
  if (!(o.smooth >= 0.0 && o.smooth <= 100.0))
    throw Error(fmt::format("smoothing sigma {} px: expected 0 (off) to 100", o.smooth));
  if (o.background_median != 0 && (o.background_median < 3 || o.background_median % 2 == 0))
    throw Error(fmt::format("background median kernel {} px: expected 0 (off) or an odd size >= 3",
                            o.background_median));
  if (o.method == ThresholdMethod::fixed && !(o.value >= 0.0 && o.value <= 255.0))
    throw Error(fmt::format("threshold {}: expected a grey level between 0 and 255", o.value));
  if (o.method == ThresholdMethod::adaptive) {
    if (o.adaptive_block < 3 || o.adaptive_block % 2 == 0)
      throw Error(fmt::format("adaptive threshold block {} px: expected an odd size >= 3",
                              o.adaptive_block));
    if (!std::isfinite(o.adaptive_offset))
      throw Error("adaptive threshold offset: expected a finite number of grey levels");
  }
}

Image8 correct_background(const Image8& grey, int kernel, FracturePolarity fractures) {
  Image8 background(grey.width, grey.height);
  cv::Mat bg = as_mat(background);
  cv::medianBlur(as_mat(grey), bg, kernel);
  Image8 out(grey.width, grey.height);
  for (std::size_t i = 0; i < grey.pixels.size(); ++i) {
    const int g = grey.pixels[i], b = background.pixels[i];
    const int v =
        fractures == FracturePolarity::dark ? 255 - std::max(0, b - g) : std::max(0, g - b);
    out.pixels[i] = static_cast<std::uint8_t>(v);
  }
  return out;
}

int otsu_threshold(const Image8& grey, const Image8& region) {
  std::array<double, 256> hist{};
  const bool masked = !region.empty();
  double n = 0.0;
  for (std::size_t i = 0; i < grey.pixels.size(); ++i) {
    if (masked && region.pixels[i] == 0) continue;
    hist[grey.pixels[i]] += 1.0;
    n += 1.0;
  }
  int lo = 0, hi = 255;
  while (lo < 256 && hist[lo] == 0.0) ++lo;
  while (hi >= 0 && hist[hi] == 0.0) --hi;
  if (lo >= hi) return -1;
  double total = 0.0;
  for (int g = 0; g < 256; ++g) total += g * hist[g];
  double w0 = 0.0, sum0 = 0.0, best = -1.0;
  int best_t = lo;
  for (int t = lo; t < hi; ++t) {
    w0 += hist[t];
    sum0 += t * hist[t];
    const double w1 = n - w0;
    if (w0 == 0.0 || w1 == 0.0) continue;
    const double m0 = sum0 / w0, m1 = (total - sum0) / w1;
    const double between = w0 * w1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      best_t = t;
    }
  }
  return best_t;
}

BinariseResult binarise(const Image8& grey, const BinariseOptions& o, const Image8& region) {
  validate(o);
  BinariseResult r;
  r.corrected = grey;
  if (o.smooth > 0.0) {
    cv::Mat m = as_mat(r.corrected);
    cv::GaussianBlur(m, m, cv::Size(0, 0), o.smooth, o.smooth, cv::BORDER_REFLECT);
  }
  if (o.background_median > 0)
    r.corrected = correct_background(r.corrected, o.background_median, o.fractures);
  r.mask = Image8(grey.width, grey.height);
  const bool dark = o.fractures == FracturePolarity::dark;
  auto apply = [&](double t) {
    r.threshold = t;
    for (std::size_t i = 0; i < r.mask.pixels.size(); ++i) {
      const double g = r.corrected.pixels[i];
      r.mask.pixels[i] = dark ? g <= t : g > t;
    }
  };
  switch (o.method) {
    case ThresholdMethod::fixed:
      apply(o.value);
      break;
    case ThresholdMethod::otsu: {
      const int t = otsu_threshold(r.corrected, region);
      if (t >= 0) apply(t);  // else: a single grey level, no fracture
      break;
    }
    case ThresholdMethod::adaptive: {
      cv::Mat dst = as_mat(r.mask);
      cv::adaptiveThreshold(as_mat(r.corrected), dst, 1, cv::ADAPTIVE_THRESH_MEAN_C,
                            dark ? cv::THRESH_BINARY_INV : cv::THRESH_BINARY, o.adaptive_block,
                            dark ? o.adaptive_offset : -o.adaptive_offset);
      break;
    }
  }
  return r;
}

}  // namespace demdfn
