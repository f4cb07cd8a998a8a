// Background correction and thresholds (see binarisation.hpp).
#include "imaging/binarisation.hpp"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "imaging/opencv_bridge.hpp"
#include "imaging/ridge_filter.hpp"

namespace demdfn {

using imaging_detail::as_mat;

const char* to_string(FracturePolarity polarity) {
  return polarity == FracturePolarity::dark ? "dark" : "bright";
}

FracturePolarity parse_fracture_polarity(const std::string& name) {
  if (name == "dark") return FracturePolarity::dark;
  if (name == "bright") return FracturePolarity::bright;
  throw Error(fmt::format("fractures '{}': expected dark or bright", name));
}

namespace {

// Median and adaptive-threshold kernels: odd, at least 3, at most 4095 px (the presets scale
// theirs with the image, to 1601 px at the largest image side of 20000 px).
constexpr int kMaxKernel = 4095;
bool odd_kernel(int size) {
  return size >= 3 && size <= kMaxKernel && size % 2 == 1;
}

}  // namespace

void validate(const BinariseOptions& o) {
  if (!(o.smooth >= 0.0 && o.smooth <= 100.0))
    throw Error(fmt::format("smoothing sigma {} px: expected 0 (off) to 100", o.smooth));
  if (!(o.ridge >= 0.0 && o.ridge <= 100.0))
    throw Error(fmt::format("line filter scale {} px: expected 0 (off) to 100", o.ridge));
  if (o.background_median != 0 && !odd_kernel(o.background_median))
    throw Error(fmt::format(
        "background median kernel {} px: expected 0 (off) or an odd size from 3 to {} (a "
        "kernel has a centre pixel)",
        o.background_median, kMaxKernel));
  // Checked whatever the method, so that a value given for a later --threshold adaptive (or
  // a preset's) is never taken silently.
  if (!odd_kernel(o.adaptive_block))
    throw Error(fmt::format(
        "adaptive threshold block {} px: expected an odd size from 3 to {} (a block has a "
        "centre pixel)",
        o.adaptive_block, kMaxKernel));
  if (o.method == ThresholdMethod::matrix_margin)
    throw Error("threshold: the matrix-value threshold applies to coordination maps, not images");
  if (o.method == ThresholdMethod::fixed && !(o.value >= 0.0 && o.value <= 255.0))
    throw Error(fmt::format("threshold {}: expected a grey level between 0 and 255", o.value));
  if (o.method == ThresholdMethod::adaptive) {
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
  for (std::size_t i = 0; i < grey.pixels.size(); ++i) {
    if (masked && region.pixels[i] == 0) continue;
    hist[grey.pixels[i]] += 1.0;
  }
  std::array<double, 256> levels{};
  for (int g = 0; g < 256; ++g) levels[g] = g;
  const auto split = otsu_split(levels, hist);
  return split ? static_cast<int>(*split) : -1;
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
  if (o.ridge > 0.0) r.corrected = ridge_filter(r.corrected, o.ridge, o.fractures);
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
    case ThresholdMethod::matrix_margin:
      break;  // refused by validate
  }
  return r;
}

}  // namespace demdfn
