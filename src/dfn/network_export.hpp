// A topology network for QGIS: layers "traces" (the network's traces), "branches" (class as
// fractopo writes it, e.g. "C - I", and length), "nodes" (class I/Y/X/E/V and degree) and
// "area", in the map's CRS when it has one.
#pragma once
#include <string>
#include <vector>

#include "dfn/gis_layers.hpp"
#include "dfn/topology.hpp"

namespace demdfn {

std::vector<GisLayer> network_layers(const Topology& topology);

// `path` ending in .gpkg: one GeoPackage with every layer; otherwise a folder (created) with
// traces.geojson, branches.geojson, nodes.geojson and, with an area, area.geojson. Returns
// the files written.
std::vector<std::string> write_network(const Topology& topology, const std::string& path);

}  // namespace demdfn
