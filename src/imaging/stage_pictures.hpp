// Pictures of each stage of the image pipeline, so that a user can judge the extraction:
//   01-grey.png        the grey image (step 1)
//   02-corrected.png  the smoothed and/or background-corrected image (step 2, when enabled)
//   03-binary.png      the threshold's mask: fractures black on white (step 3)
//   04-cleaned.png     the cleaned mask: kept fracture pixels black, pixels removed by
//                      cleaning (small components, region margin) light red, pixels added
//                      (closing, filled holes) blue (step 4)
//   05-skeleton.png    the skeleton (black) over the cleaned mask (light grey) (step 5)
//   06-traces.png      the original image, faded, with each trace drawn in its own colour and
//                      the nodes marked: ends (degree 1) small dark dots, Y nodes (3) yellow,
//                      X nodes (4 or more) magenta; the region outlined in blue. Small images
//                      are enlarged (nearest pixel, up to 4x) to at least 1000 px.
#pragma once
#include <string>
#include <vector>

#include "imaging/image_pipeline.hpp"
#include "raster/image.hpp"

namespace demdfn {

// The file name of the last picture: the traces found, over the input.
inline constexpr const char* kTracesPictureName = "06-traces.png";

ImageRgb draw_mask_picture(const Image8& mask);
ImageRgb draw_cleaning_picture(const Image8& binary, const Image8& cleaned);
ImageRgb draw_skeleton_picture(const Image8& cleaned, const Image8& skeleton);
ImageRgb draw_traces_picture(const Raster& original, const ImageDfnResult& result);

// Writes the pictures above into `dir` (which must exist) from a result computed with
// keep_stages; returns the file names written.
std::vector<std::string> write_stage_pictures(const Raster& original, const ImageDfnResult& result,
                                              const std::string& dir);

}  // namespace demdfn
