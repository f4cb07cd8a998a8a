// Format selection and file access for fracture sets; the formats live in csv_io.cpp,
// fracpaq_io.cpp, json_io.cpp (GeoJSON and demdfn JSON) and vtk_io.cpp.
#include "dfn/fracture_io.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <fstream>

#include "core/error.hpp"
#include "dfn/text_input.hpp"

namespace demdfn {

void ImportReport::note_skip(const std::string& why) {
  ++skipped;
  if (skipped_reasons.size() < 20) skipped_reasons.push_back(why);
}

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
  }
  return "unknown";
}

FractureFormat parse_fracture_format(const std::string& name) {
  for (FractureFormat f : {FractureFormat::csv, FractureFormat::fracpaq, FractureFormat::geojson,
                           FractureFormat::json, FractureFormat::vtp})
    if (name == to_string(f)) return f;
  throw Error(
      fmt::format("unknown fracture format '{}': expected one of csv, fracpaq, geojson, "
                  "json, vtp",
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
  throw Error(
      fmt::format("{}: cannot tell the fracture format from the extension '{}': use .csv, "
                  ".txt (FracPaQ), .geojson, .json or .vtp, or name the format",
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
                      "fracpaq, geojson or json",
                      source));
  }
  rep.fractures = set.size();
  rep.segments = set.segment_count();
  return set;
}

FractureSet read_fractures(const std::string& path, std::optional<FractureFormat> format,
                           const ImportOptions& options, ImportReport* report) {
  const FractureFormat f = format ? *format : format_from_path(path);
  if (f == FractureFormat::vtp) return parse_fractures("", f, path, options, report);
  const std::string text = read_text_file(path);
  return parse_fractures(text, f, path, options, report);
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
  }
  return {};
}

void write_fractures(const FractureSet& set, const std::string& path,
                     std::optional<FractureFormat> format) {
  const FractureFormat f = format ? *format : format_from_path(path);
  const std::string text = format_fractures(set, f);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(fmt::format("{}: cannot open the file for writing", path));
  out << text;
  out.flush();
  if (!out) throw Error(fmt::format("{}: write error (disk full?)", path));
}

}  // namespace demdfn
