// Steps 2 and 3 of the image pipeline: optional smoothing and background correction, and
// binarisation of the grey image into a fracture mask (1 = fracture, 0 = rock).
//
// Smoothing (smooth = sigma > 0): Gaussian blur of the grey image with that standard
// deviation in pixels, against the speckle of grains, lichen and sensor noise in photographs.
//
// Background correction (background_median = K > 0, odd, >= 3): the background is the
// median of each K x K neighbourhood (K larger than the widest fracture, so the median is
// rock); the corrected image is 255 - (background - grey) for dark fractures (rock -> 255,
// fractures darker the more they stand out) and grey - background for bright ones (rock -> 0).
// It removes uneven lighting and rock colour that changes across a photograph.
//
// Line filter (ridge = s > 0, px): the (corrected) image is replaced by the strength of thin
// lines at scales s..2s (imaging/ridge_filter.hpp), as grey levels of the same polarity, so
// that the threshold below picks thin cracks rather than the grey of the texture.
//
// Thresholds, on the (corrected) grey level g in 0..255:
//   fixed     dark fractures: g <= value; bright: g > value;
//   otsu      the same with the value from Otsu's method (raster/threshold.hpp, over the
//             histogram; computed inside the region mask when there is one). An image of a
//             single grey level has no threshold and gives an empty mask;
//   adaptive  compared with the mean of a block x block neighbourhood m:
//             dark: g <= m - offset; bright: g > m + offset.
#pragma once
#include <cstdint>
#include <string>

#include "raster/image.hpp"
#include "raster/threshold.hpp"

namespace demdfn {

enum class FracturePolarity : std::uint8_t { dark, bright };
const char* to_string(FracturePolarity polarity);
FracturePolarity parse_fracture_polarity(const std::string& name);  // "dark" | "bright"

struct BinariseOptions {
  FracturePolarity fractures = FracturePolarity::dark;
  double smooth = 0.0;        // px, Gaussian sigma; 0 = off
  int background_median = 0;  // px, odd in [3, 4095]; 0 = no background correction
  ThresholdMethod method = ThresholdMethod::otsu;
  double value = 128.0;           // fixed: grey level 0..255
  int adaptive_block = 51;        // px, odd in [3, 4095] (checked for every method)
  double adaptive_offset = 10.0;  // grey levels
  double ridge = 0.0;             // px: line filter scale (imaging/ridge_filter.hpp); 0 = off
};

// Throws demdfn::Error naming the option for a value out of range.
void validate(const BinariseOptions& options);

Image8 correct_background(const Image8& grey, int kernel, FracturePolarity fractures);

// Otsu's threshold t of the pixels where `region` is non-zero (all pixels when it is empty):
// class 0 is g <= t. Returns -1 when those pixels have a single grey level.
int otsu_threshold(const Image8& grey, const Image8& region = {});

struct BinariseResult {
  Image8 corrected;         // the image the threshold acted on (smoothed and corrected grey)
  Image8 mask;              // 0/1
  double threshold = -1.0;  // grey level used by fixed/otsu (-1 for adaptive or no threshold)
};

BinariseResult binarise(const Image8& grey, const BinariseOptions& options,
                        const Image8& region = {});

}  // namespace demdfn
