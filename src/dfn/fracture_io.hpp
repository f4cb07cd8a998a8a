// Reading and writing fracture sets. Formats:
//   csv      one segment per row: x1,y1,x2,y2[,set][,id] (optional header naming the columns,
//            which may then also include aperture); rows sharing an id form one polyline.
//   fracpaq  FracPaQ node file: one polyline per line, "x1 y1 x2 y2 ... xn yn".
//   geojson  LineString / MultiLineString features; an optional Polygon feature is the area.
//   json     demdfn's own format: lossless (ids, sets, apertures, names, domain).
//   vtp      VTK XML PolyData (ASCII) for ParaView; write only.
// Malformed input throws demdfn::Error "FILE: line L, column C: what was expected" (JSON
// formats name the element path instead of a column). Nothing is skipped silently: with
// ImportOptions::skip_invalid a bad record is skipped and counted in the ImportReport.
// docs/dfn.md has the full description of each format.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dfn/fracture.hpp"

namespace demdfn {

enum class FractureFormat { csv, fracpaq, geojson, json, vtp };
const char* to_string(FractureFormat format);
// "csv" | "fracpaq" | "geojson" | "json" | "vtp"
FractureFormat parse_fracture_format(const std::string& name);
// From the extension: .csv, .txt (FracPaQ), .geojson, .json, .vtp.
FractureFormat format_from_path(const std::string& path);

struct ImportOptions {
  bool skip_invalid = false;  // skip (and count) malformed records instead of failing
};

struct ImportReport {
  std::string source;
  FractureFormat format = FractureFormat::csv;
  std::size_t records = 0;    // lines / rows / features read (data only)
  std::size_t fractures = 0;  // fractures in the result
  std::size_t segments = 0;
  std::size_t skipped = 0;                   // records skipped (skip_invalid)
  std::size_t duplicate_points_removed = 0;  // repeated consecutive vertices dropped
  bool header = false;                       // csv: a header row was found
  std::vector<std::string> skipped_reasons;  // the first 20 messages

  void note_skip(const std::string& why);
};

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

}  // namespace demdfn
