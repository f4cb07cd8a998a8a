// Format selection and file access for fracture sets, and the checks every reader shares
// (records far outside the map); the formats live in csv_io.cpp, fracpaq_io.cpp, json_io.cpp
// (GeoJSON and demdfn JSON), ogr_io.cpp (GDAL/OGR sources) and vtk_io.cpp.
#include "dfn/fracture_io.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include "core/error.hpp"
#include "dfn/text_input.hpp"
#include "io/durable_file.hpp"
#include "io/input_file.hpp"

namespace demdfn {

void ImportReport::note_skip(const std::string& why) {
  ++skipped;
  skipped_reasons.push_back(why);
}

std::string ImportReport::skipped_text() const {
  std::string out = fmt::format(
      "# {} ({}): {} records read, {} fractures kept, {} records skipped, {} features without "
      "a geometry\n",
      source, to_string(format), records, fractures, skipped, null_geometries);
  for (const std::string& why : skipped_reasons) out += why + "\n";
  if (skipped == 0)
    for (const std::string& why : outliers) out += "flagged (kept): " + why + "\n";
  return out;
}

namespace {

// The central 98 % of the vertices along one axis, for the outlier check.
std::pair<double, double> central_range(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  return {at(0.01), at(0.99)};
}

// A record whose coordinates lie far outside where nearly all the map is: a typo (a lost
// decimal point, a swapped column) that would otherwise stretch the extent and the fit. It
// is flagged, and skipped with skip_invalid.
void check_outliers(FractureSet& set, const std::string& source, const ImportOptions& options,
                    ImportReport& report) {
  std::vector<double> xs, ys;
  for (const Fracture& f : set.fractures)
    for (Vec2 p : f.points) {
      xs.push_back(p.x);
      ys.push_back(p.y);
    }
  if (xs.size() < 100) return;
  const auto [x0, x1] = central_range(xs);
  const auto [y0, y1] = central_range(ys);
  const double wx = std::max(x1 - x0, 1e-9 * std::max(std::abs(x0), std::abs(x1)));
  const double wy = std::max(y1 - y0, 1e-9 * std::max(std::abs(y0), std::abs(y1)));
  std::vector<Fracture> kept;
  std::vector<std::string> kept_sources;
  for (std::size_t k = 0; k < set.fractures.size(); ++k) {
    const Fracture& f = set.fractures[k];
    std::string why;
    for (Vec2 p : f.points) {
      if (p.x < x0 - kOutlierSpans * wx || p.x > x1 + kOutlierSpans * wx)
        why = fmt::format("x = {} while 98 % of the map's vertices lie in x [{}, {}]", p.x, x0, x1);
      else if (p.y < y0 - kOutlierSpans * wy || p.y > y1 + kOutlierSpans * wy)
        why = fmt::format("y = {} while 98 % of the map's vertices lie in y [{}, {}]", p.y, y0, y1);
      if (!why.empty()) break;
    }
    const std::string where = k < report.fracture_sources.size() ? report.fracture_sources[k]
                                                                 : fmt::format("trace {}", k);
    if (why.empty()) {
      kept.push_back(f);
      kept_sources.push_back(where);
      continue;
    }
    const std::string msg = fmt::format(
        "{}: {}: coordinates far outside the map's extent (more than {} widths beyond it): {}; a "
        "typo in the row?",
        source, where, kOutlierSpans, why);
    report.outliers.push_back(msg);
    if (options.skip_invalid) {
      report.note_skip(msg);
    } else {
      kept.push_back(f);
      kept_sources.push_back(where);
    }
  }
  set.fractures = std::move(kept);
  report.fracture_sources = std::move(kept_sources);
}

}  // namespace

const char* to_string(FractureFormat format) {
  switch (format) {
    case FractureFormat::csv:
      return "csv";
    case FractureFormat::fracpaq:
      return "fracpaq";
    case FractureFormat::geojson:
      return "geojson";
    case FractureFormat::json:
      return "json";
    case FractureFormat::vtp:
      return "vtp";
    case FractureFormat::shapefile:
      return "shapefile";
    case FractureFormat::geopackage:
      return "geopackage";
    case FractureFormat::ogr:
      return "ogr";
  }
  return "unknown";
}

FractureFormat parse_fracture_format(const std::string& name) {
  for (FractureFormat f : {FractureFormat::csv, FractureFormat::fracpaq, FractureFormat::geojson,
                           FractureFormat::json, FractureFormat::vtp, FractureFormat::shapefile,
                           FractureFormat::geopackage, FractureFormat::ogr})
    if (name == to_string(f)) return f;
  throw Error(
      fmt::format("unknown fracture format '{}': expected one of csv, fracpaq, geojson, "
                  "json, vtp, shapefile, geopackage, ogr (any vector format GDAL reads)",
                  name));
}

FractureFormat format_from_path(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  std::string ext = (dot == std::string::npos || (slash != std::string::npos && dot < slash))
                        ? std::string()
                        : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "csv") return FractureFormat::csv;
  if (ext == "txt") return FractureFormat::fracpaq;
  if (ext == "geojson") return FractureFormat::geojson;
  if (ext == "json") return FractureFormat::json;
  if (ext == "vtp") return FractureFormat::vtp;
  if (ext == "shp") return FractureFormat::shapefile;
  if (ext == "gpkg") return FractureFormat::geopackage;
  throw Error(
      fmt::format("{}: cannot tell the fracture format from the extension '{}': use .csv, "
                  ".txt (FracPaQ), .geojson, .json, .shp, .gpkg or .vtp, or name the format "
                  "(ogr for anything else GDAL reads)",
                  path, ext.empty() ? "(none)" : "." + ext));
}

FractureSet parse_fractures(std::string_view text, FractureFormat format, const std::string& source,
                            const ImportOptions& options, ImportReport* report) {
  ImportReport local;
  ImportReport& rep = report ? *report : local;
  rep = ImportReport{};
  rep.source = source;
  rep.format = format;
  FractureSet set;
  switch (format) {
    case FractureFormat::csv:
      set = parse_csv(text, source, options, rep);
      break;
    case FractureFormat::fracpaq:
      set = parse_fracpaq(text, source, options, rep);
      break;
    case FractureFormat::geojson:
      set = parse_geojson(text, source, options, rep);
      break;
    case FractureFormat::json:
      set = parse_json(text, source, options, rep);
      break;
    case FractureFormat::vtp:
      throw Error(
          fmt::format("{}: the vtp format is write-only (for ParaView); import csv, "
                      "fracpaq, geojson, json or a GIS file",
                      source));
    case FractureFormat::shapefile:
    case FractureFormat::geopackage:
    case FractureFormat::ogr:
      throw Error(fmt::format("{}: {} is a file format read by GDAL: read it with read_fractures",
                              source, to_string(format)));
  }
  check_outliers(set, source, options, rep);
  rep.fractures = set.size();
  rep.segments = set.segment_count();
  rep.crs = set.crs;
  return set;
}

namespace {

// A file that yields no fracture (and no area polygon) is refused, naming the file: it is either
// all skipped records or not a file of its format, never an empty network passed on silently.
void require_fractures(const FractureSet& set, const std::string& path, FractureFormat f,
                       const ImportReport& rep) {
  if (!set.fractures.empty() || set.domain) return;  // an area file holds a domain only
  if (rep.skipped > 0 && !rep.skipped_reasons.empty())
    throw Error(
        fmt::format("{}: no fracture left: all {} records were skipped as invalid; the "
                    "first: {}",
                    path, rep.skipped, rep.skipped_reasons.front()));
  throw Error(
      fmt::format("{}: no fracture in the file (it holds no trace record; is it a {} "
                  "file?)",
                  path, to_string(f)));
}

}  // namespace

FractureSet read_fractures(const std::string& path, std::optional<FractureFormat> format,
                           const ImportOptions& options, ImportReport* report) {
  if (!format || *format != FractureFormat::ogr) check_input_file(path, "fracture file");
  const FractureFormat f = format ? *format : format_from_path(path);
  if (f == FractureFormat::vtp) return parse_fractures("", f, path, options, report);
  ImportReport local;
  ImportReport& rep = report ? *report : local;
  FractureSet set;
  if (f == FractureFormat::shapefile || f == FractureFormat::geopackage ||
      f == FractureFormat::ogr) {
    rep = ImportReport{};
    rep.source = path;
    rep.format = f;
    set = read_ogr(path, f, options, rep);
    check_outliers(set, path, options, rep);
    rep.fractures = set.size();
    rep.segments = set.segment_count();
    rep.crs = set.crs;
  } else {
    set = parse_fractures(read_text_file(path, "fracture file"), f, path, options, &rep);
  }
  require_fractures(set, path, f, rep);
  return set;
}

std::string format_fractures(const FractureSet& set, FractureFormat format) {
  switch (format) {
    case FractureFormat::csv:
      return format_csv(set);
    case FractureFormat::fracpaq:
      return format_fracpaq(set);
    case FractureFormat::geojson:
      return format_geojson(set);
    case FractureFormat::json:
      return format_json(set);
    case FractureFormat::vtp:
      return format_vtp(set);
    case FractureFormat::shapefile:
    case FractureFormat::geopackage:
    case FractureFormat::ogr:
      throw Error(fmt::format("the {} format is a binary GIS file: write it with write_fractures",
                              to_string(format)));
  }
  return {};
}

void write_fractures(const FractureSet& set, const std::string& path,
                     std::optional<FractureFormat> format) {
  const FractureFormat f = format ? *format : format_from_path(path);
  if (f == FractureFormat::shapefile || f == FractureFormat::geopackage ||
      f == FractureFormat::ogr) {
    write_ogr(set, path, f);
    return;
  }
  write_file_durably(path, format_fractures(set, f));
}

}  // namespace demdfn
