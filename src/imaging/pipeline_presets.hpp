// Named pipeline settings for the two kinds of input that the studies and the examples use.
#pragma once
#include "imaging/image_pipeline.hpp"

namespace demdfn {

// Photographs of outcrops (tuned on FracPaQ's Orkney photograph, docs/studies.md): smooth the
// lichen speckle (sigma 1.5 px), remove the rock's uneven tone with a 41 px median, call
// fracture what is at least 34 grey levels darker than the local median (corrected level
// <= 221), drop blobs below 100 px, close 3 px gaps, prune spurs below 15 px, bridge aligned
// gaps up to 30 px, keep traces >= 25 px.
ImagePipelineOptions outcrop_photograph_options();

// Binary fracture maps: Otsu (two grey levels), close gaps of a few pixels, drop specks below
// 30 px, bridge aligned gaps up to 25 px, keep traces >= 20 px.
ImagePipelineOptions binary_fracture_map_options();

}  // namespace demdfn
