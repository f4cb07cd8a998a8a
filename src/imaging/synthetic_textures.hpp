// Synthetic pictures of the harder kinds of fracture images, with known cracks, for tests:
//   micrograph      a thin section: grains (a Voronoi tessellation of random seeds) of varied
//                   grey, their boundaries a little darker than the grains and one pixel wide,
//                   some grains dark (opaque minerals), and thin dark cracks across them;
//   orthomosaic     a drone picture of an outcrop: rock lit unevenly, a dark pool of water
//                   and a shadow band, vegetation speckle, and dark fractures a few pixels
//                   wide.
// The cracks are drawn with render_fracture_image's coverage (synthetic_image.hpp) over the
// texture, then blurred and made noisy. Everything random comes from the seed.
#pragma once
#include <cstdint>

#include "dfn/fracture.hpp"
#include "raster/image.hpp"

namespace demdfn {

struct TexturedImage {
  Raster image;
  FractureSet cracks_px;  // the cracks as drawn, pixel coordinates (y down)
};

struct MicrographOptions {
  int width = 600, height = 600;
  int grains = 220;  // Voronoi seeds
  double grain_grey_min = 120, grain_grey_max = 230;
  double boundary_darkening = 35;  // grey levels darker than the grain, 1 px wide
  double dark_grain_fraction = 0.06;
  double dark_grain_grey = 45;
  int cracks = 8;            // straight cracks, each through most of the image
  double crack_width = 1.6;  // px
  double crack_grey = 25;
  double blur_sigma = 0.7, noise_sigma = 6;
  std::uint64_t seed = 1;
};

struct OrthomosaicOptions {
  int width = 640, height = 480;
  int fractures = 9;
  double fracture_width_min = 2.0, fracture_width_max = 3.5;  // px
  double rock_grey = 185, illumination = 60;                  // grey levels across the picture
  double water_grey = 40, shadow_grey = 70;
  double blur_sigma = 0.8, noise_sigma = 7;
  std::uint64_t seed = 1;
};

TexturedImage render_micrograph(const MicrographOptions& options);
TexturedImage render_orthomosaic(const OrthomosaicOptions& options);

}  // namespace demdfn
