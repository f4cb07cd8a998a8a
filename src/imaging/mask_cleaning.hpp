// Step 4 of the image pipeline: cleaning the fracture mask (1 = fracture), in this order:
//   close          morphological closing with a close x close elliptical kernel: bridges gaps
//                  and notches narrower than about the kernel size along a fracture
//                  (0 or 1 = off);
//   fill_holes     rock islands (background 4-connected components not touching the image
//                  border) smaller than fill_holes pixels become fracture: a hole inside a
//                  wide fracture would otherwise thin to a loop (0 = off);
//   max_width      parts wider than max_width pixels (dark grains, water, shadows: not
//                  cracks) are removed, found by opening the mask with a disc of diameter
//                  max_width + 1 and taken out with a rim of one pixel, so that they do not
//                  thin into stars of spurs; thin cracks leading into them stay (0 = off);
//   min_component  fracture 8-connected components smaller than min_component pixels are
//                  removed: specks of noise, grains, lichen (0 = off).
#pragma once
#include <cstddef>

#include "raster/image.hpp"

namespace demdfn {

struct CleanOptions {
  int close = 0;          // px
  int fill_holes = 0;     // px (area)
  int max_width = 0;      // px
  int min_component = 0;  // px (area)
};

struct CleanReport {
  std::size_t holes_filled = 0;
  std::size_t thick_pixels_removed = 0;
  std::size_t components_removed = 0;
  std::size_t components_kept = 0;
};

void validate(const CleanOptions& options);  // throws demdfn::Error naming the option

Image8 clean_mask(const Image8& mask, const CleanOptions& options, CleanReport* report = nullptr);

}  // namespace demdfn
