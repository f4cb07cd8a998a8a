// A [[dfn]] kind = "image" entry (dfn/dfn_image_source.hpp) run through the image pipeline
// for a sample: the part of the dfn/ <-> imaging/ bridge that needs the image (and OpenCV).
// The run job calls it through dfn's ImageFractureBuilder, so dfn/ never includes imaging/.
//
// Placement: with pixel_size or width the pipeline places the region as image_region.hpp
// says (a rectangle at [0, W] x [0, H], a disc centred at (D/2, D/2)). With fit (the default)
// the region's pixel bounding box is scaled uniformly to fill the sample's bounding box and
// centred in it (the aspect ratio is kept, as `dfn import --fit` does); a disc sample without
// crop or disc uses the largest disc centred in the image as its region, so the traces are
// cut at the sample's circle. offset is added last in both cases.
#pragma once
#include "dfn/dfn_image_source.hpp"
#include "dfn/fracture.hpp"
#include "imaging/image_pipeline.hpp"
#include "raster/image.hpp"

namespace demdfn {

struct ImageDfnEntry {
  Raster image;                  // as read
  ImagePipelineOptions options;  // as used: the fit resolved into region, pixel size and offset
  ImageDfnResult result;         // result.dfn in model coordinates
};

// Sets the region (disc samples) and the scale and offset that fit the region to `sample`'s
// bounding box, for an image of width x height pixels. `options.scale` must not have a pixel
// size or an image width yet.
void fit_region_to_sample(ImagePipelineOptions& options, int width, int height,
                          const Domain& sample);

// Reads the image and runs the pipeline with the entry's settings and placement for a sample
// occupying `sample`. Throws ImageSettingError (imaging/image_settings.hpp) for a bad setting
// or a region outside the image, and demdfn::Error naming the file when it cannot be read.
ImageDfnEntry extract_image_entry(const DfnImageSource& source, const Domain& sample);

}  // namespace demdfn
