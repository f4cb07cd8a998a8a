// Synthetic fracture images with known ground truth, for tests and the documentation's
// examples. A fracture set in pixel coordinates (x right, y down, as in the image) is drawn as
// dark (or bright) lines of varying width on a background, then blurred and made noisy:
//   - each fracture gets a width drawn uniformly from [line_width_min, line_width_max], which
//     also varies smoothly along it by +- width_variation (relative, a sine of period
//     `variation_period` px with a random phase);
//   - a pixel's coverage is the anti-aliased fraction of it within half the local width of
//     the centre line (round ends: the line's end points are the centres of its end caps,
//     which is where a medial axis ends);
//   - optional linear illumination gradient (grey levels from left to right);
//   - Gaussian blur (blur_sigma px), then Gaussian noise (noise_sigma grey levels), rounded
//     and clamped to 8 bits.
// Everything random comes from the seed (core/rng.hpp), so an image is reproducible.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "dfn/fracture.hpp"
#include "imaging/image_region.hpp"
#include "raster/image.hpp"

namespace demdfn {

struct SyntheticImageOptions {
  int width = 512, height = 512;
  double line_width_min = 3.0, line_width_max = 5.0;  // px
  double width_variation = 0.2;                       // relative amplitude along a fracture
  double variation_period = 90.0;                     // px
  double background = 200.0, fracture = 50.0;         // grey levels
  double illumination = 0.0;                          // grey levels added from left to right
  double blur_sigma = 1.0;                            // px, 0 = none
  double noise_sigma = 8.0;                           // grey levels, 0 = none
  std::uint64_t seed = 1;
};

// Renders `traces` (pixel coordinates) into an 8-bit grey Raster. Throws demdfn::Error for
// a non-positive size or widths.
Raster render_fracture_image(const FractureSet& traces, const SyntheticImageOptions& options);

// The example images shipped with demdfn, each with its ground truth.
struct ExampleImage {
  std::string name;  // file stem, e.g. "case1_crossed"
  std::string description;
  FractureSet truth_px;  // as drawn, pixel coordinates (the whole drawing)
  SyntheticImageOptions render;
  ImageRegion region;        // the part a model uses
  double pixel_size = 2e-4;  // m per pixel
};

// Case 1 of Xu et al. (2021): crossed fractures (X and T/Y junctions, a bent trace, an
// isolated one) in a 500 x 500 px image, 0.2 mm per pixel: a 100 mm x 100 mm sample.
ExampleImage example_crossed_fractures();
// Case 2: a fracture-trace map continuing beyond a disc of radius 250 px centred in a
// 560 x 560 px image, 0.2 mm per pixel: a Brazilian disc of diameter 100 mm.
ExampleImage example_disc_map();

// The example's ground truth as the pipeline should return it: clipped to the region and in
// model coordinates (y up, placed as image_region.hpp describes).
FractureSet example_truth_model(const ExampleImage& example);

// Writes NAME.png, NAME_truth_px.csv (as drawn) and NAME_truth.json (model coordinates) for
// every example into `dir` (created if needed); returns the file names written.
std::vector<std::string> write_example_images(const std::string& dir);

}  // namespace demdfn
