// Vector layers through GDAL/OGR's C API, and fracture sets written as GeoPackage or Shapefile.
#include "dfn/gis_layers.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <fmt/core.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>

#include <filesystem>
#include <memory>

#include "core/error.hpp"
#include "dfn/area_rings.hpp"
#include "dfn/gdal_session.hpp"

namespace demdfn {

namespace {

namespace fs = std::filesystem;

struct DatasetCloser {
  void operator()(void* h) const { GDALClose(static_cast<GDALDatasetH>(h)); }
};
struct SrsDeleter {
  void operator()(void* h) const {
    OSRDestroySpatialReference(static_cast<OGRSpatialReferenceH>(h));
  }
};
struct FeatureDeleter {
  void operator()(void* h) const { OGR_F_Destroy(static_cast<OGRFeatureH>(h)); }
};

const char* driver_name(FractureFormat format, const std::string& path) {
  switch (format) {
    case FractureFormat::geopackage:
      return "GPKG";
    case FractureFormat::shapefile:
      return "ESRI Shapefile";
    case FractureFormat::geojson:
      return "GeoJSON";
    default:
      throw Error(
          fmt::format("{}: GIS layers are written as GeoPackage (.gpkg), Shapefile (.shp) "
                      "or GeoJSON (.geojson), not {}",
                      path, to_string(format)));
  }
}

OGRFieldType ogr_type(GisField::Type t) {
  switch (t) {
    case GisField::Type::integer:
      return OFTInteger64;
    case GisField::Type::real:
      return OFTReal;
    case GisField::Type::text:
      return OFTString;
  }
  return OFTString;
}

OGRwkbGeometryType ogr_geometry(GisLayer::Geometry g) {
  switch (g) {
    case GisLayer::Geometry::line:
      return wkbLineString;
    case GisLayer::Geometry::point:
      return wkbPoint;
    case GisLayer::Geometry::polygon:
      return wkbMultiPolygon;
  }
  return wkbUnknown;
}

OGRGeometryH ring_geometry(const std::vector<Vec2>& ring, double s) {
  OGRGeometryH r = OGR_G_CreateGeometry(wkbLinearRing);
  for (Vec2 p : ring) OGR_G_AddPoint_2D(r, p.x / s, p.y / s);
  if (!ring.empty()) OGR_G_AddPoint_2D(r, ring.front().x / s, ring.front().y / s);
  return r;
}

// The feature's geometry in the file's unit (model metres divided by the CRS's factor).
OGRGeometryH geometry_of(const GisLayer& layer, const GisFeature& f, double s) {
  switch (layer.geometry) {
    case GisLayer::Geometry::line: {
      OGRGeometryH g = OGR_G_CreateGeometry(wkbLineString);
      for (Vec2 p : f.points) OGR_G_AddPoint_2D(g, p.x / s, p.y / s);
      return g;
    }
    case GisLayer::Geometry::point: {
      OGRGeometryH g = OGR_G_CreateGeometry(wkbPoint);
      if (!f.points.empty()) OGR_G_SetPoint_2D(g, 0, f.points[0].x / s, f.points[0].y / s);
      return g;
    }
    case GisLayer::Geometry::polygon:
      break;
  }
  OGRGeometryH mp = OGR_G_CreateGeometry(wkbMultiPolygon);
  for (const auto& part : f.polygons) {
    OGRGeometryH poly = OGR_G_CreateGeometry(wkbPolygon);
    for (const auto& ring : part) OGR_G_AddGeometryDirectly(poly, ring_geometry(ring, s));
    OGR_G_AddGeometryDirectly(mp, poly);
  }
  return mp;
}

void set_value(OGRFeatureH f, int k, const GisValue& v) {
  if (std::holds_alternative<std::int64_t>(v))
    OGR_F_SetFieldInteger64(f, k, std::get<std::int64_t>(v));
  else if (std::holds_alternative<double>(v))
    OGR_F_SetFieldDouble(f, k, std::get<double>(v));
  else if (std::holds_alternative<std::string>(v))
    OGR_F_SetFieldString(f, k, std::get<std::string>(v).c_str());
  else
    OGR_F_SetFieldNull(f, k);
}

void write_layer(GDALDatasetH ds, const GisLayer& layer, OGRSpatialReferenceH srs, double s,
                 const std::string& path) {
  OGRLayerH l =
      GDALDatasetCreateLayer(ds, layer.name.c_str(), srs, ogr_geometry(layer.geometry), nullptr);
  if (!l)
    throw Error(fmt::format("{}: GDAL cannot create layer '{}': {}", path, layer.name,
                            gdal::QuietErrors::last()));
  for (const GisField& field : layer.fields) {
    OGRFieldDefnH fd = OGR_Fld_Create(field.name.c_str(), ogr_type(field.type));
    const OGRErr err = OGR_L_CreateField(l, fd, TRUE);
    OGR_Fld_Destroy(fd);
    if (err != OGRERR_NONE)
      throw Error(fmt::format("{}: GDAL cannot create field '{}' of layer '{}': {}", path,
                              field.name, layer.name, gdal::QuietErrors::last()));
  }
  if (OGR_L_StartTransaction(l) != OGRERR_NONE)
    throw Error(fmt::format("{}: GDAL cannot write layer '{}': {}", path, layer.name,
                            gdal::QuietErrors::last()));
  for (const GisFeature& feature : layer.features) {
    std::unique_ptr<void, FeatureDeleter> fh(OGR_F_Create(OGR_L_GetLayerDefn(l)));
    auto* f = static_cast<OGRFeatureH>(fh.get());
    for (std::size_t k = 0; k < layer.fields.size() && k < feature.values.size(); ++k)
      set_value(f, static_cast<int>(k), feature.values[k]);
    OGR_F_SetGeometryDirectly(f, geometry_of(layer, feature, s));
    if (OGR_L_CreateFeature(l, f) != OGRERR_NONE)
      throw Error(fmt::format("{}: GDAL cannot write a feature of layer '{}': {}", path, layer.name,
                              gdal::QuietErrors::last()));
  }
  if (OGR_L_CommitTransaction(l) != OGRERR_NONE)
    throw Error(fmt::format("{}: GDAL cannot write layer '{}': {}", path, layer.name,
                            gdal::QuietErrors::last()));
}

}  // namespace

void write_gis_layers(const std::string& path, FractureFormat format,
                      const std::vector<GisLayer>& layers, const std::optional<MapCrs>& crs) {
  const char* name = driver_name(format, path);
  if (format != FractureFormat::geopackage && layers.size() != 1)
    throw Error(
        fmt::format("{}: a {} file holds one layer, {} given: write one file per layer "
                    "or a GeoPackage",
                    path, to_string(format), layers.size()));
  gdal::register_drivers();
  gdal::QuietErrors quiet;
  GDALDriverH driver = GDALGetDriverByName(name);
  if (!driver) throw Error(fmt::format("{}: this GDAL has no {} driver", path, name));
  std::error_code ec;
  if (fs::exists(path, ec)) GDALDeleteDataset(driver, path.c_str());
  if (fs::exists(path, ec)) fs::remove(path, ec);
  std::unique_ptr<void, DatasetCloser> ds(
      GDALCreate(driver, path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (!ds)
    throw Error(
        fmt::format("{}: GDAL cannot create the file: {}", path, gdal::QuietErrors::last()));
  std::unique_ptr<void, SrsDeleter> srs;
  if (crs && !crs->wkt.empty()) {
    srs.reset(OSRNewSpatialReference(crs->wkt.c_str()));
    OSRSetAxisMappingStrategy(static_cast<OGRSpatialReferenceH>(srs.get()),
                              OAMS_TRADITIONAL_GIS_ORDER);
  }
  const double s = crs ? crs->to_metre : 1.0;
  for (const GisLayer& layer : layers)
    write_layer(static_cast<GDALDatasetH>(ds.get()), layer,
                static_cast<OGRSpatialReferenceH>(srs.get()), s, path);
  // Closing flushes: an error reported there (disk full) is a failed write.
  CPLErrorReset();
  GDALClose(static_cast<GDALDatasetH>(ds.release()));
  if (CPLGetLastErrorType() >= CE_Failure)
    throw Error(
        fmt::format("{}: GDAL could not finish writing: {}", path, gdal::QuietErrors::last()));
}

GisLayer traces_layer(const FractureSet& set, const std::string& name) {
  GisLayer layer;
  layer.name = name;
  layer.geometry = GisLayer::Geometry::line;
  using T = GisField::Type;
  layer.fields = {{"id", T::integer},
                  {"set", T::integer},
                  {"aperture", T::real},
                  {"name", T::text},
                  {"length", T::real}};
  for (const Fracture& f : set.fractures) {
    GisFeature g;
    g.points = f.points;
    g.values = {f.id, static_cast<std::int64_t>(f.set),
                f.aperture ? GisValue{*f.aperture} : GisValue{},
                f.name.empty() ? GisValue{} : GisValue{f.name}, f.length()};
    layer.features.push_back(std::move(g));
  }
  return layer;
}

GisLayer area_layer(const Domain& domain, const std::string& name) {
  GisLayer layer;
  layer.name = name;
  layer.geometry = GisLayer::Geometry::polygon;
  layer.fields = {{"area", GisField::Type::real}};
  GisFeature g;
  g.polygons = polygon_parts(domain);
  g.values = {domain.area()};
  layer.features.push_back(std::move(g));
  return layer;
}

void write_ogr(const FractureSet& set, const std::string& path, FractureFormat format) {
  if (format == FractureFormat::geopackage) {
    std::vector<GisLayer> layers{traces_layer(set)};
    if (set.domain) layers.push_back(area_layer(*set.domain));
    write_gis_layers(path, format, layers, set.crs);
    return;
  }
  if (format != FractureFormat::shapefile)
    throw Error(fmt::format("{}: write GIS files as .gpkg or .shp (format {} is read only)", path,
                            to_string(format)));
  // A Shapefile holds one geometry type: the area goes beside it as STEM_area.shp.
  write_gis_layers(path, format, {traces_layer(set, fs::path(path).stem().string())}, set.crs);
  if (set.domain) {
    const fs::path p(path);
    const std::string area_path =
        (p.parent_path() / (p.stem().string() + "_area" + p.extension().string())).string();
    write_gis_layers(area_path, format, {area_layer(*set.domain, p.stem().string() + "_area")},
                     set.crs);
  }
}

}  // namespace demdfn
