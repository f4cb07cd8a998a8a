// Vector layers written through GDAL/OGR, for QGIS and ArcGIS: a GeoPackage holds several
// layers in one file; a Shapefile or a GeoJSON file holds one (write one file per layer).
// Used for fracture sets (traces and their area) and for topology networks (traces,
// branches, nodes). Coordinates are model metres; with a CRS whose unit is not the metre they
// are written back in that unit, so the file matches its CRS.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/vec2.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/map_crs.hpp"

namespace demdfn {

struct GisField {
  enum class Type : std::uint8_t { integer, real, text };
  std::string name;
  Type type = Type::integer;
};

using GisValue = std::variant<std::monostate, std::int64_t, double, std::string>;  // none: null

struct GisFeature {
  std::vector<Vec2> points;  // a line string, or a single point
  // Polygon layers: the parts, each an exterior ring and its holes (without closing points).
  std::vector<std::vector<std::vector<Vec2>>> polygons;
  std::vector<GisValue> values;  // one per field of the layer
};

struct GisLayer {
  enum class Geometry : std::uint8_t { line, point, polygon };
  std::string name;
  Geometry geometry = Geometry::line;
  std::vector<GisField> fields;
  std::vector<GisFeature> features;
};

// Writes the layers to `path` (replacing the file) with the driver of `format`: geopackage
// (any number of layers), shapefile or geojson (exactly one). Throws demdfn::Error naming the
// path when GDAL cannot write it.
void write_gis_layers(const std::string& path, FractureFormat format,
                      const std::vector<GisLayer>& layers, const std::optional<MapCrs>& crs);

// The traces of a set as a line layer (fields id, set, aperture, name, length) and its
// domain as a polygon layer named "area".
GisLayer traces_layer(const FractureSet& set, const std::string& name = "traces");
GisLayer area_layer(const Domain& domain, const std::string& name = "area");

}  // namespace demdfn
