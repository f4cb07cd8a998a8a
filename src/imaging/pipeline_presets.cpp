#include "imaging/pipeline_presets.hpp"

namespace demdfn {

ImagePipelineOptions outcrop_photograph_options() {
  ImagePipelineOptions o;
  o.binarise.smooth = 1.5;
  o.binarise.background_median = 41;
  o.binarise.method = ThresholdMethod::fixed;
  o.binarise.value = 221;
  o.clean.close = 3;
  o.clean.min_component = 100;
  o.graph.spur = 15.0;
  o.graph.bridge_gap = 30.0;
  o.min_length = 25.0;
  return o;
}

ImagePipelineOptions binary_fracture_map_options() {
  ImagePipelineOptions o;
  o.clean.close = 5;
  o.clean.min_component = 30;
  o.graph.bridge_gap = 25.0;
  o.min_length = 20.0;
  return o;
}

}  // namespace demdfn
