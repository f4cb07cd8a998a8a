// Output folder of the image-to-DFN pipeline (see image_outputs.hpp).
#include "imaging/image_outputs.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "imaging/stage_pictures.hpp"

namespace demdfn {

nlohmann::json to_json(const ImagePipelineOptions& o) {
  using nlohmann::json;
  json region = {{"kind", o.region.kind == ImageRegion::Kind::whole       ? "whole"
                          : o.region.kind == ImageRegion::Kind::rectangle ? "rectangle"
                                                                          : "disc"}};
  if (o.region.kind == ImageRegion::Kind::rectangle)
    region["rectangle_px"] = {o.region.x0, o.region.y0, o.region.x1, o.region.y1};
  if (o.region.kind == ImageRegion::Kind::disc)
    region["disc_px"] = {o.region.cx, o.region.cy, o.region.r};
  json scale = json::object();
  if (o.scale.pixel_size) scale["pixel_size"] = *o.scale.pixel_size;
  if (o.scale.image_width) scale["image_width"] = *o.scale.image_width;
  scale["offset"] = {o.scale.offset.x, o.scale.offset.y};
  return {
      {"grey", {{"mode", to_string(o.grey.mode)}, {"stretch", o.grey.stretch}}},
      {"binarise",
       {{"fractures", to_string(o.binarise.fractures)},
        {"smooth", o.binarise.smooth},
        {"background_median", o.binarise.background_median},
        {"ridge", o.binarise.ridge},
        {"method", to_string(o.binarise.method)},
        {"value", o.binarise.value},
        {"adaptive_block", o.binarise.adaptive_block},
        {"adaptive_offset", o.binarise.adaptive_offset}}},
      {"clean",
       {{"close", o.clean.close},
        {"fill_holes", o.clean.fill_holes},
        {"max_width", o.clean.max_width},
        {"min_component", o.clean.min_component}}},
      {"thinning", to_string(o.thinning)},
      {"graph",
       {{"spur", o.graph.spur},
        {"junction_merge", o.graph.junction_merge},
        {"junction_merge_factor", o.graph.junction_merge_factor},
        {"bridge_gap", o.graph.bridge_gap},
        {"bridge_angle_deg", o.graph.bridge_angle_deg}}},
      {"nodes",
       {{"centre", o.nodes.centre},
        {"junctions", o.nodes.junctions},
        {"ends", o.nodes.ends},
        {"fit_length", o.nodes.fit_length},
        {"direction_length", o.nodes.direction_length}}},
      {"traces",
       {{"tolerance", o.traces.tolerance},
        {"join", o.traces.join},
        {"join_angle_deg", o.traces.join_angle_deg},
        {"direction_length", o.traces.direction_length},
        {"min_length", o.min_length}}},
      {"region", region},
      {"region_margin", o.region_margin},
      {"scale", scale},
  };
}

std::vector<std::string> write_image_dfn_outputs(const Raster& original,
                                                 const ImageDfnResult& result,
                                                 const ImagePipelineOptions& options,
                                                 const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw Error(fmt::format("{}: cannot create the output directory{}", dir,
                            ec ? " (" + ec.message() + ")" : ""));
  std::vector<std::string> written;
  for (const char* name : {"dfn.csv", "dfn.txt", "dfn.geojson", "dfn.json", "dfn.vtp"}) {
    write_fractures(result.dfn, (fs::path(dir) / name).string());
    written.emplace_back(name);
  }
  nlohmann::json report = to_json(result.report);
  report["options"] = to_json(options);
  const std::string report_path = (fs::path(dir) / "report.json").string();
  std::ofstream out(report_path);
  out << report.dump(2) << '\n';
  if (!out) throw Error(fmt::format("{}: cannot write the report", report_path));
  written.emplace_back("report.json");
  for (std::string& name : write_stage_pictures(original, result, dir))
    written.push_back(std::move(name));
  return written;
}

}  // namespace demdfn
