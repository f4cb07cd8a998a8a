// Fracture traces and target areas from any vector source GDAL/OGR reads (Shapefile,
// GeoPackage, and with the ogr format FlatGeobuf, GML, ...). Every layer is read unless one
// is named: LineString and MultiLineString features are traces (curves are linearised),
// Polygon and MultiPolygon features the target area; features without a geometry are
// skipped and counted. The layers' CRS must agree; coordinates come out in metres.
#include <cpl_conv.h>
#include <fmt/core.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <string_view>

#include "core/error.hpp"
#include "dfn/area_rings.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/gdal_session.hpp"

namespace demdfn {

namespace {

struct DatasetCloser {
  void operator()(void* h) const { GDALClose(static_cast<GDALDatasetH>(h)); }
};
struct FeatureDeleter {
  void operator()(void* h) const { OGR_F_Destroy(static_cast<OGRFeatureH>(h)); }
};
struct GeometryDeleter {
  void operator()(void* h) const { OGR_G_DestroyGeometry(static_cast<OGRGeometryH>(h)); }
};
using FeaturePtr = std::unique_ptr<void, FeatureDeleter>;
using GeometryPtr = std::unique_ptr<void, GeometryDeleter>;

const char* driver_of(FractureFormat format) {
  switch (format) {
    case FractureFormat::shapefile:
      return "ESRI Shapefile";
    case FractureFormat::geopackage:
      return "GPKG";
    default:
      return nullptr;
  }
}

// The fields demdfn reads, found by name whatever their case.
struct FieldIndex {
  int id = -1, set = -1, aperture = -1, name = -1;
  explicit FieldIndex(OGRFeatureDefnH defn) {
    for (int k = 0; k < OGR_FD_GetFieldCount(defn); ++k) {
      std::string n = OGR_Fld_GetNameRef(OGR_FD_GetFieldDefn(defn, k));
      std::transform(n.begin(), n.end(), n.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (n == "id") id = k;
      if (n == "set") set = k;
      if (n == "aperture") aperture = k;
      if (n == "name") name = k;
    }
  }
};

std::vector<Vec2> points_of(OGRGeometryH g, const std::string& where, ImportReport& report) {
  std::vector<Vec2> pts;
  const int n = OGR_G_GetPointCount(g);
  for (int k = 0; k < n; ++k) {
    const Vec2 p{OGR_G_GetX(g, k), OGR_G_GetY(g, k)};
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw Error(fmt::format("{}: vertex {} is not a finite number", where, k + 1));
    if (!pts.empty() && pts.back() == p) {
      ++report.duplicate_points_removed;
      continue;
    }
    pts.push_back(p);
  }
  return pts;
}

std::vector<Vec2> line_of(OGRGeometryH g, const std::string& where, ImportReport& report) {
  std::vector<Vec2> pts = points_of(g, where, report);
  if (pts.size() < 2)
    throw Error(fmt::format("{}: a trace needs at least two distinct vertices, found {}", where,
                            pts.size()));
  return pts;
}

void add_polygon(OGRGeometryH poly, const std::string& where, ImportReport& report,
                 std::vector<std::vector<Vec2>>& rings) {
  for (int r = 0; r < OGR_G_GetGeometryCount(poly); ++r) {
    std::vector<Vec2> ring = points_of(OGR_G_GetGeometryRef(poly, r), where, report);
    if (ring.size() > 2 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3)
      throw Error(fmt::format("{}: ring {} has fewer than three distinct vertices", where, r + 1));
    rings.push_back(std::move(ring));
  }
}

std::string layer_names(GDALDatasetH ds) {
  std::string names;
  for (int k = 0; k < GDALDatasetGetLayerCount(ds); ++k)
    names += (k ? ", " : "") + std::string(OGR_L_GetName(GDALDatasetGetLayer(ds, k)));
  return names.empty() ? "(none)" : names;
}

struct Reader {
  const std::string& path;
  const ImportOptions& options;
  ImportReport& report;
  FractureSet out;
  std::vector<std::vector<Vec2>> rings;
  std::vector<bool> has_id;

  void read_layer(OGRLayerH layer) {
    const std::string lname = OGR_L_GetName(layer);
    read_crs(layer, lname);
    const FieldIndex fields(OGR_L_GetLayerDefn(layer));
    OGR_L_ResetReading(layer);
    while (FeaturePtr feat{OGR_L_GetNextFeature(layer)}) {
      auto* f = static_cast<OGRFeatureH>(feat.get());
      ++report.records;
      const std::string label = fmt::format("layer {}, feature {}", lname, OGR_F_GetFID(f));
      try {
        read_feature(f, fields, label);
      } catch (const Error& e) {
        if (!options.skip_invalid) throw;
        report.note_skip(e.what());
      }
    }
  }

  void read_crs(OGRLayerH layer, const std::string& lname) {
    OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(layer);
    if (!srs) return;
    // GeoPackage's reserved "undefined" systems (srs_id 0 and -1, which GDAL gives a layer
    // written without a CRS) name no CRS: the map is in unknown units, as a CSV file.
    const char* name = OSRGetName(srs);
    if (name && std::string_view(name).starts_with("Undefined ")) return;
    char* wkt = nullptr;
    const char* opts[] = {"FORMAT=WKT2", nullptr};
    OSRExportToWktEx(srs, &wkt, opts);
    const std::string def = wkt ? wkt : "";
    CPLFree(wkt);
    const MapCrs crs = map_crs(def, fmt::format("{}: layer {}", path, lname));
    if (out.crs && !same_crs(*out.crs, crs))
      throw Error(
          fmt::format("{}: layer {} is in {} but an earlier layer is in {}; reproject the "
                      "layers to one CRS",
                      path, lname, crs.describe(), out.crs->describe()));
    if (!out.crs) out.crs = crs;
  }

  void read_feature(OGRFeatureH f, const FieldIndex& fields, const std::string& label) {
    const std::string where = path + ": " + label;
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    if (!g || OGR_G_IsEmpty(g)) {
      ++report.null_geometries;
      return;
    }
    GeometryPtr linear;
    if (OGR_G_HasCurveGeometry(g, TRUE)) {
      linear.reset(OGR_G_GetLinearGeometry(g, 0.0, nullptr));
      g = static_cast<OGRGeometryH>(linear.get());
    }
    const OGRwkbGeometryType type = wkbFlatten(OGR_G_GetGeometryType(g));
    if (type == wkbPolygon) return add_polygon(g, where, report, rings);
    if (type == wkbMultiPolygon) {
      for (int k = 0; k < OGR_G_GetGeometryCount(g); ++k)
        add_polygon(OGR_G_GetGeometryRef(g, k), where, report, rings);
      return;
    }
    std::vector<std::vector<Vec2>> lines;
    if (type == wkbLineString) {
      lines.push_back(line_of(g, where, report));
    } else if (type == wkbMultiLineString) {
      for (int k = 0; k < OGR_G_GetGeometryCount(g); ++k)
        lines.push_back(
            line_of(OGR_G_GetGeometryRef(g, k), fmt::format("{}, part {}", where, k), report));
    } else {
      throw Error(
          fmt::format("{}: unsupported geometry type {}: expected LineString or "
                      "MultiLineString traces, or a Polygon / MultiPolygon target area",
                      where, OGRGeometryTypeToName(type)));
    }
    Fracture proto;
    const bool id_given = fields.id >= 0 && OGR_F_IsFieldSetAndNotNull(f, fields.id);
    if (id_given) proto.id = OGR_F_GetFieldAsInteger64(f, fields.id);
    if (fields.set >= 0 && OGR_F_IsFieldSetAndNotNull(f, fields.set))
      proto.set = OGR_F_GetFieldAsInteger(f, fields.set);
    if (fields.aperture >= 0 && OGR_F_IsFieldSetAndNotNull(f, fields.aperture))
      proto.aperture = OGR_F_GetFieldAsDouble(f, fields.aperture);
    if (fields.name >= 0 && OGR_F_IsFieldSetAndNotNull(f, fields.name))
      proto.name = OGR_F_GetFieldAsString(f, fields.name);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      Fracture fr = proto;
      fr.points = std::move(lines[k]);
      out.fractures.push_back(std::move(fr));
      has_id.push_back(id_given && k == 0);
      report.fracture_sources.push_back(lines.size() == 1 ? label
                                                          : fmt::format("{}, part {}", label, k));
    }
  }

  void finish() {
    std::int64_t next = 0;
    for (std::size_t k = 0; k < out.fractures.size(); ++k)
      if (has_id[k]) next = std::max(next, out.fractures[k].id + 1);
    for (std::size_t k = 0; k < out.fractures.size(); ++k)
      if (!has_id[k]) out.fractures[k].id = next++;
    const double s = out.crs ? out.crs->to_metre : 1.0;
    if (s != 1.0) {
      for (auto& fr : out.fractures)
        for (auto& p : fr.points) p = s * p;
      for (auto& ring : rings)
        for (auto& p : ring) p = s * p;
    }
    if (!rings.empty()) {
      try {
        out.domain = domain_from_rings(std::move(rings));
      } catch (const Error& e) {
        throw Error(fmt::format("{}: the target area: {}", path, e.what()));
      }
    }
  }
};

}  // namespace

FractureSet read_ogr(const std::string& path, FractureFormat format, const ImportOptions& options,
                     ImportReport& report) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(fmt::format("{}: no such file", path));
  gdal::register_drivers();
  gdal::QuietErrors quiet;
  const char* only = driver_of(format);
  const char* drivers[] = {only, nullptr};
  std::unique_ptr<void, DatasetCloser> ds(GDALOpenEx(
      path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, only ? drivers : nullptr, nullptr, nullptr));
  if (!ds)
    throw Error(fmt::format("{}: GDAL cannot read it as a {} vector file: {}", path,
                            only ? to_string(format) : "GIS",
                            gdal::QuietErrors::last("not a vector format GDAL knows")));
  auto* h = static_cast<GDALDatasetH>(ds.get());
  Reader reader{path, options, report, {}, {}, {}};
  if (!options.layer.empty()) {
    OGRLayerH layer = GDALDatasetGetLayerByName(h, options.layer.c_str());
    if (!layer)
      throw Error(fmt::format("{}: no layer '{}'; the layers are: {}", path, options.layer,
                              layer_names(h)));
    reader.read_layer(layer);
  } else {
    for (int k = 0; k < GDALDatasetGetLayerCount(h); ++k)
      reader.read_layer(GDALDatasetGetLayer(h, k));
  }
  reader.finish();
  reader.out.y_axis = YAxis::up;
  return std::move(reader.out);
}

}  // namespace demdfn
