// CRS decoding through GDAL's OSR C API.
#include "dfn/map_crs.hpp"

#include <cpl_conv.h>
#include <fmt/core.h>
#include <ogr_srs_api.h>

#include <memory>

#include "core/error.hpp"
#include "dfn/gdal_session.hpp"

namespace demdfn {

namespace {

struct SrsDeleter {
  void operator()(void* h) const {
    OSRDestroySpatialReference(static_cast<OGRSpatialReferenceH>(h));
  }
};
using SrsHandle = std::unique_ptr<void, SrsDeleter>;

SrsHandle parse_srs(const std::string& definition, const std::string& context) {
  gdal::QuietErrors quiet;
  SrsHandle srs(OSRNewSpatialReference(nullptr));
  if (OSRSetFromUserInput(static_cast<OGRSpatialReferenceH>(srs.get()), definition.c_str()) !=
      OGRERR_NONE)
    throw Error(fmt::format("{}: coordinate reference system '{}' is not known to GDAL: {}",
                            context, definition.substr(0, 80),
                            gdal::QuietErrors::last("not understood")));
  return srs;
}

}  // namespace

std::string MapCrs::describe() const {
  std::string s = authority.empty() ? name : fmt::format("{} ({})", authority, name);
  return fmt::format("{}, unit {}{}", s, unit,
                     to_metre == 1.0 ? "" : fmt::format(" ({} m, converted to metres)", to_metre));
}

MapCrs map_crs(const std::string& definition, const std::string& context) {
  const SrsHandle srs = parse_srs(definition, context);
  auto* h = static_cast<OGRSpatialReferenceH>(srs.get());
  MapCrs crs;
  if (const char* n = OSRGetName(h)) crs.name = n;
  if (OSRIsGeographic(h))
    throw Error(fmt::format(
        "{}: the map is in a geographic CRS ({}): coordinates are longitude and latitude in "
        "degrees, so lengths and areas cannot be measured; reproject it to a projected CRS in "
        "metres first (e.g. ogr2ogr -t_srs EPSG:32633 out.gpkg in.gpkg, with the UTM zone of "
        "the outcrop); if the coordinates are not degrees, the file names the wrong CRS (GDAL "
        "takes GeoJSON without a \"crs\" to be WGS 84): assign the right one with ogr2ogr "
        "-a_srs",
        context, crs.name.empty() ? definition : crs.name));
  if (!OSRIsProjected(h) && !OSRIsLocal(h))
    throw Error(fmt::format(
        "{}: the map's CRS ({}) is neither projected nor local: demdfn needs coordinates in "
        "a plane with a linear unit (metres, feet); reproject the map",
        context, crs.name.empty() ? definition : crs.name));
  char* unit = nullptr;
  crs.to_metre = OSRGetLinearUnits(h, &unit);
  if (unit) crs.unit = unit;
  if (!(crs.to_metre > 0.0))
    throw Error(fmt::format("{}: the map's CRS ({}) has no linear unit", context, crs.name));
  if (OSRAutoIdentifyEPSG(h) == OGRERR_NONE || OSRGetAuthorityName(h, nullptr)) {
    const char* auth = OSRGetAuthorityName(h, nullptr);
    const char* code = OSRGetAuthorityCode(h, nullptr);
    if (auth && code) crs.authority = fmt::format("{}:{}", auth, code);
  }
  char* wkt = nullptr;
  const char* options[] = {"FORMAT=WKT2", nullptr};
  if (OSRExportToWktEx(h, &wkt, options) == OGRERR_NONE && wkt) crs.wkt = wkt;
  CPLFree(wkt);
  return crs;
}

bool same_crs(const MapCrs& a, const MapCrs& b) {
  if (!a.authority.empty() && a.authority == b.authority) return true;
  gdal::QuietErrors quiet;
  const SrsHandle sa = parse_srs(a.wkt, "CRS"), sb = parse_srs(b.wkt, "CRS");
  const char* options[] = {"IGNORE_DATA_AXIS_TO_SRS_AXIS_MAPPING=YES", "CRITERION=EQUIVALENT",
                           nullptr};
  return OSRIsSameEx(static_cast<OGRSpatialReferenceH>(sa.get()),
                     static_cast<OGRSpatialReferenceH>(sb.get()), options) != 0;
}

}  // namespace demdfn
