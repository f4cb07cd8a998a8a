// JSON form of the image pipeline's report (see image_report.hpp).
#include "imaging/image_report.hpp"

#include <nlohmann/json.hpp>

namespace demdfn {

nlohmann::json to_json(const ImageReport& r) {
  using nlohmann::json;
  json degrees = json::object();
  for (const auto& [d, n] : r.nodes_by_degree) degrees[std::to_string(d)] = n;
  json nodes = json::array();
  for (const ImageNodeInfo& n : r.nodes)
    nodes.push_back({{"pixel", {n.pixel.x, n.pixel.y}},
                     {"position", {n.position.x, n.position.y}},
                     {"degree", n.degree}});
  return {
      {"image",
       {{"source", r.source},
        {"width", r.width},
        {"height", r.height},
        {"channels", r.channels},
        {"bit_depth", r.bit_depth},
        {"white_is_zero", r.white_is_zero},
        {"pixels", r.pixels},
        {"region", r.region},
        {"region_pixels", r.region_pixels}}},
      {"binary",
       {{"threshold", r.threshold},
        {"foreground_pixels", r.foreground_pixels},
        {"foreground_fraction", r.foreground_fraction},
        {"cleaned_pixels", r.cleaned_pixels},
        {"cleaned_fraction", r.cleaned_fraction},
        {"holes_filled", r.clean.holes_filled},
        {"thick_pixels_removed", r.clean.thick_pixels_removed},
        {"components_removed", r.clean.components_removed},
        {"components_kept", r.clean.components_kept},
        {"mean_width_px", r.mean_width_px}}},
      {"skeleton",
       {{"pixels", r.skeleton_pixels},
        {"length_px", r.skeleton_length_px},
        {"isolated_pixels", r.isolated_pixels},
        {"branches_before_pruning", r.branches_before_pruning},
        {"branches_after_pruning", r.branches_after_pruning},
        {"spurs_removed", r.graph.spurs_removed},
        {"spur_length_px", r.graph.spur_length},
        {"junctions_merged", r.graph.junctions_merged},
        {"short_loops_removed", r.graph.short_loops_removed},
        {"gaps_bridged", r.graph.gaps_bridged},
        {"bridge_length_px", r.graph.bridge_length},
        {"points_centred", r.refinement.points_centred},
        {"junctions_moved", r.refinement.junctions_moved},
        {"ends_extended", r.refinement.ends_extended},
        {"end_extension_px", r.refinement.end_extension},
        {"branch_length_px", r.branch_length_px},
        {"nodes_by_degree", degrees},
        {"nodes", nodes}}},
      {"traces",
       {{"assembled", r.traces_assembled},
        {"pieces_after_clip", r.pieces_after_clip},
        {"too_short", r.traces_too_short},
        {"count", r.traces},
        {"length_outside_px", r.length_outside_px},
        {"length_too_short_px", r.length_too_short_px},
        {"total_length_px", r.total_length_px},
        {"total_length", r.total_length},
        {"unit", r.unit},
        {"pixel_size", r.pixel_size}}},
  };
}

}  // namespace demdfn
