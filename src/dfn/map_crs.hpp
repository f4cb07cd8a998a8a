// Coordinate reference systems of GIS trace maps (read through GDAL's OSR). demdfn measures
// lengths and areas in the map's plane, so a map must be in a projected (or local) CRS with a
// linear unit; its coordinates are converted to metres when the unit is another one (feet,
// kilometres). A geographic CRS (longitude/latitude in degrees) is refused: lengths in
// degrees mean nothing, and the map must be reprojected first (e.g. with ogr2ogr -t_srs).
#pragma once
#include <string>

namespace demdfn {

struct MapCrs {
  std::string name;       // e.g. "ETRS89 / TM35FIN(E,N)"
  std::string authority;  // e.g. "EPSG:3067", empty when the CRS has no authority code
  std::string wkt;        // the full definition (WKT2), for writing it back
  std::string unit;       // the map's linear unit as the CRS names it ("metre", "US survey foot")
  double to_metre = 1.0;  // metres per map unit

  // "EPSG:3067 (ETRS89 / TM35FIN(E,N)), metre" for reports.
  std::string describe() const;
};

// The CRS of a map from its definition as GDAL accepts it: "EPSG:3067",
// "urn:ogc:def:crs:EPSG::3067", WKT or a PROJ string. Throws demdfn::Error naming `context`
// for a definition GDAL does not know, a geographic CRS (with the advice to reproject) or a
// CRS without a linear unit.
MapCrs map_crs(const std::string& definition, const std::string& context);

// True when both describe the same CRS (GDAL's comparison, ignoring axis order).
bool same_crs(const MapCrs& a, const MapCrs& b);

}  // namespace demdfn
