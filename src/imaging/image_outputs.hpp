// Everything `demdfn dfn from-image` writes into its output folder:
//   dfn.csv, dfn.txt (FracPaQ), dfn.geojson, dfn.json, dfn.vtp   the DFN in model units, in
//        every format dfn/fracture_io.hpp writes;
//   report.json   the ImageReport (image_report.hpp) and the options used;
//   01-grey.png ... 06-traces.png   the stage pictures (stage_pictures.hpp).
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "imaging/image_pipeline.hpp"

namespace demdfn {

nlohmann::json to_json(const ImagePipelineOptions& options);

// Writes the files above into `dir` (created if needed); returns the file names written.
// Throws demdfn::Error naming a file that cannot be written.
std::vector<std::string> write_image_dfn_outputs(const Raster& original,
                                                 const ImageDfnResult& result,
                                                 const ImagePipelineOptions& options,
                                                 const std::string& dir);

}  // namespace demdfn
