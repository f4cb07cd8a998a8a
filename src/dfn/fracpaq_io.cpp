// FracPaQ node files: one trace (polyline) per line, "x1 y1 x2 y2 ... xn yn". Values are
// separated by any run of tabs, spaces or commas; trailing separators are allowed; lines end
// in LF, CRLF or a lone CR; blank lines are ignored. Trace ids are 0, 1, ... in file order.
// FracPaQ traces maps on images, so its coordinates are pixel-like with y pointing down: the
// reader says so (YAxis::down), and the writer mirrors y within the traces' bounding box, so
// that FracPaQ shows a demdfn map the right way up and reading it back restores it.
#include <fmt/core.h>

#include "core/error.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/text_input.hpp"

namespace demdfn {
namespace {

bool is_separator(char c) {
  return c == ' ' || c == '\t' || c == ',' || c == '\f' || c == '\v';
}

}  // namespace

FractureSet parse_fracpaq(std::string_view text, const std::string& source,
                          const ImportOptions& options, ImportReport& report) {
  FractureSet out;
  std::vector<double> values;
  std::vector<std::size_t> columns;
  for (const TextLine& line : split_lines(text)) {
    values.clear();
    columns.clear();
    const std::string_view s = line.text;
    std::size_t k = 0;
    std::string error;
    while (k < s.size() && error.empty()) {
      while (k < s.size() && is_separator(s[k])) ++k;
      if (k >= s.size()) break;
      std::size_t e = k;
      while (e < s.size() && !is_separator(s[e])) ++e;
      double v;
      if (!parse_number(s.substr(k, e - k), v)) {
        error = located(source, line.number, k + 1,
                        fmt::format("expected a number ({} coordinate of point {}), found {}",
                                    values.size() % 2 ? "y" : "x", values.size() / 2 + 1,
                                    quoted(s.substr(k, e - k))));
        break;
      }
      values.push_back(v);
      columns.push_back(k + 1);
      k = e;
    }
    if (error.empty() && values.empty()) continue;  // blank line
    ++report.records;
    if (error.empty() && values.size() % 2 != 0)
      error = located(source, line.number, columns.back(),
                      fmt::format("expected an even number of coordinates (x y pairs), found {}: "
                                  "the last x has no y",
                                  values.size()));
    if (error.empty() && values.size() < 4)
      error = located(source, line.number, columns.front(),
                      "expected at least two points (x1 y1 x2 y2) for a trace, found one");
    Fracture f;
    if (error.empty()) {
      for (std::size_t v = 0; v < values.size(); v += 2) {
        const Vec2 p{values[v], values[v + 1]};
        if (!f.points.empty() && f.points.back().x == p.x && f.points.back().y == p.y) {
          ++report.duplicate_points_removed;
          continue;
        }
        f.points.push_back(p);
      }
      if (f.points.size() < 2)
        error = located(source, line.number, columns.front(),
                        "trace has zero length (all its points coincide)");
    }
    if (!error.empty()) {
      if (!options.skip_invalid) throw Error(error);
      report.note_skip(error);
      continue;
    }
    f.id = static_cast<std::int64_t>(out.fractures.size());
    out.fractures.push_back(std::move(f));
    report.fracture_sources.push_back(fmt::format("line {}", line.number));
  }
  out.y_axis = YAxis::down;
  return out;
}

std::string format_fracpaq(const FractureSet& set) {
  std::string out;
  const Box b = set.bounds();
  const double mirror = set.y_axis == YAxis::up && !b.empty() ? b.y0 + b.y1 : 0.0;
  for (const auto& f : set.fractures) {
    for (std::size_t k = 0; k < f.points.size(); ++k) {
      if (k) out += '\t';
      const double y = set.y_axis == YAxis::up ? mirror - f.points[k].y : f.points[k].y;
      out += fmt::format("{}\t{}", f.points[k].x, y);
    }
    out += '\n';
  }
  return out;
}

}  // namespace demdfn
