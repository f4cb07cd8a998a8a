// Pipeline settings named by the kind of image, every size scaled to the image: lengths in
// pixels grow with the image's shorter side relative to 512 px (FracPaQ's Orkney photograph,
// on which the outcrop preset was tuned), areas with its square, kernels stay odd, so that a
// preset traces a fracture alike in a picture of 263 or of 4000 pixels. At 512 px:
//   outcrop-photo      photographs of outcrops: smooth the lichen speckle (sigma 1.5), remove
//                      the rock's uneven tone with a 41 px median, call fracture what is at
//                      least 34 grey levels darker than the local median (corrected level
//                      <= 221), close 3 px gaps, drop blobs below 100 px, prune spurs below
//                      15 px, bridge aligned gaps up to 30 px, keep traces >= 25 px;
//   drone-orthomosaic  orthomosaics of whole outcrops, lit unevenly, with pools of water,
//                      shadows and vegetation: the line filter at 1.5 px on the grey smoothed
//                      at 1 px (water and shadows are wide, so only their edges respond, and
//                      edges are suppressed; specks are round), Otsu on its strength, close
//                      5 px gaps (the filter's edge term cuts a line beside a crossing one),
//                      parts wider than 8 px removed, specks below 30 px dropped, spurs below
//                      10 px pruned, gaps up to 20 px bridged, traces >= 20 px kept;
//   thin-section       micrographs: thin dark cracks across grains of varied grey, grain
//                      boundaries fainter than the cracks, dark (opaque) grains: the line
//                      filter at 1.5 px on the grey smoothed at 1 px (imaging/ridge_filter.hpp),
//                      Otsu on its strength, close 5 px gaps, parts wider than 6 px (dark
//                      grains) removed, specks below 25 px dropped, spurs below 8 px pruned,
//                      gaps up to 12 px bridged, traces >= 15 px kept;
//   binary-map         binary fracture maps: Otsu (two grey levels), close 5 px gaps, drop specks
//                      below 30 px, bridge aligned gaps up to 25 px, keep traces >= 20 px.
#pragma once
#include <cstdint>
#include <string>

#include "imaging/image_pipeline.hpp"

namespace demdfn {

enum class ImageKind : std::uint8_t { outcrop_photo, drone_orthomosaic, thin_section, binary_map };
const char* to_string(ImageKind kind);  // "outcrop-photo", ...
// Throws demdfn::Error listing the kinds for an unknown name.
ImageKind parse_image_kind(const std::string& name);

// The preset for an image of width x height pixels (<= 0: the 512 px reference).
ImagePipelineOptions preset_options(ImageKind kind, int width = 0, int height = 0);

}  // namespace demdfn
