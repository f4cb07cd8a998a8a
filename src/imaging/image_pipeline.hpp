// Image to DFN: the whole pipeline from a picture of fractures (outcrop photograph, thin
// section, binary fracture map) to a FractureSet in model units. docs/imaging.md describes
// every step and parameter; each step has its own file:
//   1 grey conversion        grey_conversion.hpp
//   2 background correction  binarisation.hpp   (optional)
//   3 binarisation           binarisation.hpp   (fixed, Otsu, adaptive; dark or bright)
//   4 cleaning               mask_cleaning.hpp  (closing, hole filling, small components)
//   5 thinning               thinning.hpp       (Zhang-Suen or Guo-Hall)
//   6 skeleton graph         skeleton_graph.hpp (ends, junction clusters, branches)
//   7 graph cleanup          graph_cleanup.hpp  (spurs, split X junctions, gaps)
//  7b node refinement        node_refinement.hpp (junctions on the fractures, ends at tips)
//   8 traces                 trace_assembly.hpp (Douglas-Peucker, joining through junctions)
//   9 region and scale       image_region.hpp   (crop / disc, pixel size, y up, placement)
//  10 minimum trace length   (here: pieces shorter than min_length px after clipping)
#pragma once
#include <string>
#include <vector>

#include "dfn/fracture.hpp"
#include "imaging/binarisation.hpp"
#include "imaging/graph_cleanup.hpp"
#include "imaging/grey_conversion.hpp"
#include "imaging/image_region.hpp"
#include "imaging/image_report.hpp"
#include "imaging/mask_cleaning.hpp"
#include "imaging/node_refinement.hpp"
#include "imaging/trace_assembly.hpp"
#include "raster/image.hpp"
#include "raster/skeleton_graph.hpp"
#include "raster/thinning.hpp"

namespace demdfn {

struct ImagePipelineOptions {
  GreyOptions grey;
  BinariseOptions binarise;
  CleanOptions clean{.close = 0, .fill_holes = 10, .max_width = 0, .min_component = 10};
  ThinningMethod thinning = ThinningMethod::zhang_suen;
  GraphCleanupOptions graph;
  NodeRefinementOptions nodes;
  TraceOptions traces;
  double min_length = 10.0;  // px; shorter traces (after clipping) are dropped
  ImageRegion region;
  // Pixels farther than this outside the region are rock before thinning (px); < 0: the
  // larger of 16 px and twice the spur length.
  double region_margin = -1.0;
  ImageScale scale;
  bool keep_stages = true;  // keep the intermediate images in the result (for pictures)

  // Throws demdfn::Error naming the first option out of range (region checked against the
  // image in extract_fractures).
  void validate() const;
};

// Intermediate images, in pixel coordinates of the input.
struct ImageStages {
  Image8 grey;       // step 1
  Image8 corrected;  // step 2 (empty when smoothing and background correction are off)
  Image8 binary;     // step 3, 0/1
  Image8 cleaned;    // step 4 (and region margin), 0/1
  Image8 skeleton;   // step 5, 0/1
};

struct ImageDfnResult {
  FractureSet dfn;  // model coordinates, with the region as its domain
  // The same traces in pixel coordinates (y down), one per fracture of `dfn`.
  std::vector<std::vector<Vec2>> traces_px;
  SkeletonGraph graph;  // after cleanup, pixel coordinates
  ImageReport report;
  ImageStages stages;  // empty images unless keep_stages
  ImageRegion region;  // as given in the options
  PixelToModel to_model;
};

ImageDfnResult extract_fractures(const Raster& image, const ImagePipelineOptions& options);
// read_image + extract_fractures.
ImageDfnResult extract_fractures_from_file(const std::string& path,
                                           const ImagePipelineOptions& options);

}  // namespace demdfn
