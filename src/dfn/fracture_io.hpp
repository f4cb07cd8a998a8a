// Reading and writing fracture sets. Formats:
//   csv        one segment per row: x1,y1,x2,y2[,set][,id] (optional header naming the
//              columns, which may then also include aperture); rows sharing an id form one
//              polyline.
//   fracpaq    FracPaQ node file: one polyline per line, "x1 y1 x2 y2 ... xn yn", in image
//              pixel coordinates (y down).
//   geojson    LineString / MultiLineString features; Polygon / MultiPolygon features are the
//              target area; an optional "crs" member (as QGIS and fractopo write it).
//   json       demdfn's own format: lossless (ids, sets, apertures, names, domain).
//   shapefile, geopackage, ogr   any vector source GDAL/OGR reads (ogr_io.cpp), lines as
//              traces and polygons as the target area, with the CRS of its layers.
//   vtp        VTK XML PolyData (ASCII) for ParaView; write only.
// Malformed input throws demdfn::Error "FILE: line L, column C: what was expected" (JSON
// formats name the element path instead of a column, OGR sources the layer and feature).
// Nothing is skipped silently: with ImportOptions::skip_invalid a bad record is skipped, and
// every one is listed in the ImportReport with its reason. Features without a geometry (null
// or empty, which RFC 7946 allows) are skipped and counted. Records whose coordinates lie far
// outside the rest of the map (a lost decimal point) are flagged in the report, and skipped
// and listed with skip_invalid. A geographic CRS is refused, another unit than metres converted
// (dfn/map_crs.hpp). docs/dfn.md has the full description of each format.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

enum class FractureFormat { csv, fracpaq, geojson, json, vtp, shapefile, geopackage, ogr };
const char* to_string(FractureFormat format);
// "csv" | "fracpaq" | "geojson" | "json" | "vtp" | "shapefile" | "geopackage" | "ogr"
FractureFormat parse_fracture_format(const std::string& name);
// From the extension: .csv, .txt (FracPaQ), .geojson, .json, .vtp, .shp, .gpkg.
FractureFormat format_from_path(const std::string& path);

struct ImportOptions {
  bool skip_invalid = false;  // skip (and list) malformed records instead of failing
  std::string layer;          // OGR sources: read only this layer (default: all of them)
};

struct ImportReport {
  std::string source;
  FractureFormat format = FractureFormat::csv;
  std::size_t records = 0;    // lines / rows / features read (data only)
  std::size_t fractures = 0;  // fractures in the result
  std::size_t segments = 0;
  std::size_t skipped = 0;                   // records skipped (skip_invalid)
  std::size_t null_geometries = 0;           // features with a null or empty geometry, skipped
  std::size_t duplicate_points_removed = 0;  // repeated consecutive vertices dropped
  bool header = false;                       // csv: a header row was found
  std::vector<std::string> skipped_reasons;  // every skipped record: where, and why
  std::vector<std::string> outliers;         // records far outside the map (kOutlierSpans)
  // Where each fracture of the result came from ("line 12", "features[3]"), for messages.
  std::vector<std::string> fracture_sources;
  std::optional<MapCrs> crs;  // the map's CRS, when the file gives one

  void note_skip(const std::string& why);
  // The skip report: a header with the counts, then one line per skipped record (and the
  // flagged outliers when they were kept).
  std::string skipped_text() const;
};

// Records far outside the map: a vertex more than kOutlierSpans widths of the central 98 %
// of all vertices (per axis) beyond it. Checked when the set has at least 100 vertices.
inline constexpr double kOutlierSpans = 10.0;

// Reads a file; the format is taken from the extension unless given.
FractureSet read_fractures(const std::string& path, std::optional<FractureFormat> format = {},
                           const ImportOptions& options = {}, ImportReport* report = nullptr);
// Parses text already in memory; `source` names it in messages.
FractureSet parse_fractures(std::string_view text, FractureFormat format, const std::string& source,
                            const ImportOptions& options = {}, ImportReport* report = nullptr);

// Writes a file; the format is taken from the extension unless given.
void write_fractures(const FractureSet& set, const std::string& path,
                     std::optional<FractureFormat> format = {});
std::string format_fractures(const FractureSet& set, FractureFormat format);

// Per-format entry points (used by parse_fractures / format_fractures).
FractureSet parse_fracpaq(std::string_view text, const std::string& source,
                          const ImportOptions& options, ImportReport& report);
FractureSet parse_csv(std::string_view text, const std::string& source,
                      const ImportOptions& options, ImportReport& report);
FractureSet parse_geojson(std::string_view text, const std::string& source,
                          const ImportOptions& options, ImportReport& report);
FractureSet parse_json(std::string_view text, const std::string& source,
                       const ImportOptions& options, ImportReport& report);
std::string format_fracpaq(const FractureSet& set);
std::string format_csv(const FractureSet& set);
std::string format_geojson(const FractureSet& set);
std::string format_json(const FractureSet& set);
std::string format_vtp(const FractureSet& set);
// OGR sources (ogr_io.cpp): read a file, write a GeoPackage or a Shapefile.
FractureSet read_ogr(const std::string& path, FractureFormat format, const ImportOptions& options,
                     ImportReport& report);
void write_ogr(const FractureSet& set, const std::string& path, FractureFormat format);

}  // namespace demdfn
