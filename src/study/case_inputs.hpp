// The fracture inputs of the paper's two case studies, prepared in a study's input/ folder:
//   case 1: an image of crossed fractures through the image pipeline (src/imaging): by default
//           demdfn's own example (imaging/synthetic_image.hpp, drawn with its ground truth),
//           or a user's photograph / binary map (--image); or a trace map (--traces, e.g.
//           FracPaQ's thin-section map cropped with --crop);
//   case 2: a fracture-trace map cut to the Brazilian disc: by default the ground truth of
//           demdfn's example disc map, or a user's trace file (--traces, e.g. FracPaQ's
//           SD11A.txt, mapped inside a circle).
// Either way the traces are scaled to the sample (an image's width or a map's extent maps
// onto the sample width), cut to the sample, written as input/dfn.csv (the models' [[dfn]]
// file) and described for the report. A trace map keeps its orientation unless its y axis
// points down (image-like files such as FracPaQ's; --flip-y auto, the default), and the report
// shows it as given beside the DFN on the sample (input/map_and_model.png).
#pragma once
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "dfn/fracture.hpp"
#include "dfn/transform.hpp"

namespace demdfn {

struct CaseSource {
  std::string image;          // a picture of fractures (case 1)
  bool binary_image = false;  // the picture is a binary fracture map, not a photograph
  std::string traces;         // a trace file (any format of dfn/fracture_io.hpp)
  std::optional<std::array<double, 4>> crop;  // x0, y0, x1, y1 of the trace map, its units
  FlipY flip_y = FlipY::automatic;            // of the trace map (dfn/transform.hpp)
};

struct CaseInput {
  std::string description;  // one sentence for the report
  std::filesystem::path dfn_file;
  FractureSet dfn;                                 // model coordinates, cut to the sample
  double sample_width = 0.0, sample_height = 0.0;  // case 1: the rectangle the image maps onto
  std::vector<std::string> pictures;               // input pictures, relative to the study folder
  std::vector<std::string> report_pictures;        // those of them the report shows
  nlohmann::json facts;  // counts, lengths, pipeline accuracy on the example's ground truth
};

// `sample_width`: the rectangle's width (case 1); its height follows the image or map.
CaseInput prepare_case_1(const CaseSource& source, double sample_width,
                         const std::filesystem::path& study_dir);
// `diameter`: the Brazilian disc (case 2), centred at (D/2, D/2).
CaseInput prepare_case_2(const CaseSource& source, double diameter,
                         const std::filesystem::path& study_dir);

}  // namespace demdfn
