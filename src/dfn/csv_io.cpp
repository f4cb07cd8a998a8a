// CSV of segments. Columns x1,y1,x2,y2[,set][,id] by position, or named by a header row
// (any order; names x1 y1 x2 y2 set id aperture, case-insensitive). Blank lines and lines
// starting with '#' are ignored. Rows sharing an id form one polyline: they must be
// consecutive, each must start exactly where the previous one ended, and they must have the
// same set. Without an id column every row is its own fracture (ids 0, 1, ...).
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <unordered_map>

#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/text_input.hpp"

namespace demdfn {
namespace {

enum Column { c_x1, c_y1, c_x2, c_y2, c_set, c_id, c_aperture, c_count };
constexpr std::array<const char*, c_count> kNames = {"x1",  "y1", "x2",      "y2",
                                                     "set", "id", "aperture"};

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

}  // namespace

FractureSet parse_csv(std::string_view text, const std::string& source,
                      const ImportOptions& options, ImportReport& report) {
  FractureSet out;
  std::array<int, c_count> col;
  col.fill(-1);
  std::size_t expected_fields = 0;
  bool layout_known = false;
  // id -> line of the fracture that used it (for the "not consecutive" message)
  std::unordered_map<std::int64_t, std::size_t> id_line;
  bool last_open = false;  // the previous accepted row may be continued

  for (const TextLine& line : split_lines(text)) {
    const std::string_view t = trim(line.text);
    if (t.empty() || t.front() == '#') continue;
    const auto fields = split_csv_fields(line.text);
    if (!layout_known) {
      layout_known = true;
      double probe;
      if (!parse_number(fields[0].text, probe)) {
        // Header row.
        report.header = true;
        for (std::size_t k = 0; k < fields.size(); ++k) {
          const std::string name = lower(fields[k].text);
          const auto it = std::find(kNames.begin(), kNames.end(), name);
          if (it == kNames.end())
            throw Error(located(source, line.number, fields[k].column,
                                fmt::format("unknown column {} in the header: expected x1, y1, "
                                            "x2, y2, set, id or aperture",
                                            quoted(fields[k].text))));
          const auto c = static_cast<std::size_t>(it - kNames.begin());
          if (col[c] >= 0)
            throw Error(located(source, line.number, fields[k].column,
                                fmt::format("column {} appears twice in the header", name)));
          col[c] = static_cast<int>(k);
        }
        for (int c = c_x1; c <= c_y2; ++c)
          if (col[c] < 0)
            throw Error(located(source, line.number, 1,
                                fmt::format("the header has no {} column; x1, y1, x2 and y2 are "
                                            "required",
                                            kNames[c])));
        expected_fields = fields.size();
        continue;
      }
      if (fields.size() < 4 || fields.size() > 6)
        throw Error(located(
            source, line.number, 1,
            fmt::format("expected 4 to 6 fields x1,y1,x2,y2[,set][,id], found {}", fields.size())));
      for (std::size_t k = 0; k < fields.size(); ++k) col[k] = static_cast<int>(k);
      expected_fields = fields.size();
    }
    ++report.records;
    std::string error;
    auto fail = [&](std::size_t column, const std::string& message) {
      if (error.empty()) error = located(source, line.number, column, message);
    };
    if (fields.size() != expected_fields) {
      fail(fields.size() > expected_fields ? fields[expected_fields].column : line.text.size() + 1,
           fmt::format("expected {} fields ({}), found {}", expected_fields,
                       report.header ? "as in the header" : "as in the first row", fields.size()));
    }
    double xy[4] = {0, 0, 0, 0};
    std::int64_t set = 0, id = static_cast<std::int64_t>(out.fractures.size());
    bool has_id = col[c_id] >= 0;
    std::optional<double> aperture;
    if (error.empty()) {
      for (int c = c_x1; c <= c_y2; ++c) {
        const CsvField& f = fields[col[c]];
        if (!parse_number(f.text, xy[c]))
          fail(f.column,
               fmt::format("expected a number for {}, found {}", kNames[c], quoted(f.text)));
      }
      if (col[c_set] >= 0) {
        const CsvField& f = fields[col[c_set]];
        if (!parse_integer(f.text, set) || set < INT32_MIN || set > INT32_MAX)
          fail(f.column, fmt::format("expected an integer set id, found {}", quoted(f.text)));
      }
      if (has_id) {
        const CsvField& f = fields[col[c_id]];
        if (!parse_integer(f.text, id))
          fail(f.column, fmt::format("expected an integer fracture id, found {}", quoted(f.text)));
      }
      if (col[c_aperture] >= 0 && !fields[col[c_aperture]].text.empty()) {
        const CsvField& f = fields[col[c_aperture]];
        double a;
        if (!parse_number(f.text, a) || a < 0.0)
          fail(f.column,
               fmt::format("expected a non-negative aperture (or an empty field), found {}",
                           quoted(f.text)));
        else
          aperture = a;
      }
    }
    if (error.empty() && xy[0] == xy[2] && xy[1] == xy[3])
      fail(fields[col[c_x1]].column,
           fmt::format("segment has zero length: both ends are ({}, {})", xy[0], xy[1]));
    // Polyline continuation.
    bool extend = false;
    if (error.empty() && has_id) {
      const auto it = id_line.find(id);
      if (it != id_line.end()) {
        const Fracture& last = out.fractures.back();
        const std::size_t idc = fields[col[c_id]].column;
        if (!last_open || last.id != id)
          fail(idc, fmt::format("id {} was already used by the fracture starting at line {}; rows "
                                "of one fracture must be consecutive",
                                id, it->second));
        else if (last.points.back().x != xy[0] || last.points.back().y != xy[1])
          fail(fields[col[c_x1]].column,
               fmt::format("row continues fracture id {} but starts at ({}, {}) instead of the "
                           "previous row's end ({}, {})",
                           id, xy[0], xy[1], last.points.back().x, last.points.back().y));
        else if (last.set != set)
          fail(col[c_set] >= 0 ? fields[col[c_set]].column : 1,
               fmt::format("row continues fracture id {} with set {} but the fracture has set {}",
                           id, set, last.set));
        else if (last.aperture != aperture)
          fail(fields[col[c_aperture]].column,
               fmt::format("row continues fracture id {} with a different aperture", id));
        else
          extend = true;
      }
    }
    if (!error.empty()) {
      if (!options.skip_invalid) throw Error(error);
      report.note_skip(error);
      last_open = false;
      continue;
    }
    if (extend) {
      out.fractures.back().points.push_back(Vec2{xy[2], xy[3]});
    } else {
      Fracture f;
      f.id = id;
      f.set = static_cast<std::int32_t>(set);
      f.aperture = aperture;
      f.points = {Vec2{xy[0], xy[1]}, Vec2{xy[2], xy[3]}};
      if (has_id) id_line.emplace(id, line.number);
      out.fractures.push_back(std::move(f));
      report.fracture_sources.push_back(fmt::format("line {}", line.number));
    }
    last_open = true;
  }
  return out;
}

std::string format_csv(const FractureSet& set) {
  // Polylines are told apart by their ids, so ids must be unique.
  std::unordered_map<std::int64_t, std::size_t> seen;
  for (std::size_t k = 0; k < set.fractures.size(); ++k) {
    const auto [it, fresh] = seen.emplace(set.fractures[k].id, k);
    if (!fresh)
      throw Error(
          fmt::format("csv export: fractures {} and {} share id {}; CSV rows of one "
                      "fracture are joined by id, so ids must be unique (renumber them "
                      "or use the json format)",
                      it->second, k, set.fractures[k].id));
  }
  bool any_aperture = false;
  for (const auto& f : set.fractures) any_aperture |= f.aperture.has_value();
  std::string out = any_aperture ? "x1,y1,x2,y2,set,id,aperture\n" : "x1,y1,x2,y2,set,id\n";
  for (const auto& f : set.fractures)
    for (std::size_t k = 0; k + 1 < f.points.size(); ++k) {
      out += fmt::format("{},{},{},{},{},{}", f.points[k].x, f.points[k].y, f.points[k + 1].x,
                         f.points[k + 1].y, f.set, f.id);
      if (any_aperture) out += f.aperture ? fmt::format(",{}", *f.aperture) : ",";
      out += '\n';
    }
  return out;
}

}  // namespace demdfn
