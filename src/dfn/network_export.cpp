#include "dfn/network_export.hpp"

#include <filesystem>

#include "core/error.hpp"

namespace demdfn {

std::vector<GisLayer> network_layers(const Topology& t) {
  using T = GisField::Type;
  std::vector<GisLayer> layers{traces_layer(t.traces)};
  GisLayer branches{"branches",
                    GisLayer::Geometry::line,
                    {{"trace_id", T::integer}, {"connection", T::text}, {"length", T::real}},
                    {}};
  for (const TopologyBranch& b : t.branches)
    branches.features.push_back(
        {b.points, {}, {t.traces.fractures[b.trace].id, std::string(to_string(b.type)), b.length}});
  GisLayer nodes{
      "nodes", GisLayer::Geometry::point, {{"class", T::text}, {"degree", T::integer}}, {}};
  for (const TopologyNode& n : t.nodes)
    nodes.features.push_back(
        {{n.position}, {}, {std::string(to_string(n.type)), static_cast<std::int64_t>(n.degree)}});
  layers.push_back(std::move(branches));
  layers.push_back(std::move(nodes));
  if (t.area) layers.push_back(area_layer(*t.area));
  return layers;
}

std::vector<std::string> write_network(const Topology& t, const std::string& path) {
  namespace fs = std::filesystem;
  const std::vector<GisLayer> layers = network_layers(t);
  if (fs::path(path).extension() == ".gpkg") {
    write_gis_layers(path, FractureFormat::geopackage, layers, t.traces.crs);
    return {path};
  }
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw Error(path + ": cannot create the folder: " + ec.message());
  std::vector<std::string> files;
  for (const GisLayer& layer : layers) {
    const std::string file = (fs::path(path) / (layer.name + ".geojson")).string();
    write_gis_layers(file, FractureFormat::geojson, {layer}, t.traces.crs);
    files.push_back(file);
  }
  return files;
}

}  // namespace demdfn
