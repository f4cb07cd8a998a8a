// A line (ridge) filter for thin cracks: at each pixel, the Hessian of the grey image smoothed
// at scale s has a largest eigenvalue l1: a dark line on a bright background curves the grey
// up across the line (l1 large and positive). A step edge (two grains of different grey, the
// rim of a dark grain, of water or of a shadow) curves the grey too, beside the edge, but
// where the grey also slopes, while a line's centre is flat: the strength
// s^2 l1 - s |grad| (scale-normalised, after Lindeberg 1998) is, for a line of width w << s
// and contrast C, about 0.4 C w / s at its centre, and for a step of contrast C at most
// 0.07 C beside it; a wide dark area is flat inside. The slope term also weakens a line for
// a few pixels beside a crossing line (the preset's closing mends it). The strength is taken
// at the largest of the scales s, s sqrt 2, 2 s (negative: 0) and mapped to grey levels so
// that the pipeline's thresholds work on it unchanged: 255 - strength for dark fractures
// (lines dark on white), the strength for bright ones; the strength at the 99.5th percentile
// of the pixels with a line is 255. Thin cracks a few pixels wide stand out of a textured or
// unevenly lit background (grains of a thin section, lichen), where a grey threshold follows
// the texture.
#pragma once
#include "imaging/binarisation.hpp"
#include "raster/image.hpp"

namespace demdfn {

// `scale` in px (> 0): about the half width of the cracks to find.
Image8 ridge_filter(const Image8& grey, double scale, FracturePolarity fractures);

}  // namespace demdfn
