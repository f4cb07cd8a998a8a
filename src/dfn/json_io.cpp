// JSON fracture formats: GeoJSON (LineString / MultiLineString features, optional Polygon area)
// and demdfn's own lossless format:
//   {"format": "demdfn-fractures", "version": 1,
//    "domain": {"shape": "rectangle", "x0":..,"y0":..,"x1":..,"y1":..}
//            | {"shape": "circle", "centre": [cx, cy], "radius": r},      (optional)
//    "fractures": [{"id": 0, "set": 0, "points": [[x, y], ...],
//                   "aperture": a, "name": "..."}, ...]}                  (last two optional)
// Numbers are written in their shortest round-trip form, so a write/read cycle is exact.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "dfn/fracture_io.hpp"

namespace demdfn {
namespace {

using json = nlohmann::json;

json parse_or_throw(std::string_view text, const std::string& source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // Turn the byte offset into a line and column.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t k = 0; k < at; ++k) {
      if (text[k] == '\n' || (text[k] == '\r' && (k + 1 >= text.size() || text[k + 1] != '\n'))) {
        ++line;
        column = 1;
      } else if (text[k] != '\r') {
        ++column;
      }
    }
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw Error(
        fmt::format("{}: line {}, column {}: invalid JSON: {}", source, line, column, what));
  }
}

[[noreturn]] void fail_at(const std::string& source, const std::string& path,
                          const std::string& message) {
  throw Error(fmt::format("{}: {}: {}", source, path, message));
}

double number_at(const json& v, const std::string& source, const std::string& path) {
  if (!v.is_number()) fail_at(source, path, fmt::format("expected a number, found {}", v.dump()));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail_at(source, path, "expected a finite number");
  return d;
}

std::int64_t integer_at(const json& v, const std::string& source, const std::string& path) {
  if (!v.is_number_integer())
    fail_at(source, path, fmt::format("expected an integer, found {}", v.dump()));
  return v.get<std::int64_t>();
}

Vec2 position_at(const json& v, const std::string& source, const std::string& path) {
  if (!v.is_array() || v.size() < 2 || v.size() > 3)
    fail_at(source, path, fmt::format("expected a position [x, y], found {}", v.dump()));
  return {number_at(v[0], source, path + "[0]"), number_at(v[1], source, path + "[1]")};
}

// Points of a line string; consecutive duplicates dropped (and counted).
std::vector<Vec2> line_at(const json& v, const std::string& source, const std::string& path,
                          ImportReport& report, bool dedupe = true) {
  if (!v.is_array()) fail_at(source, path, "expected an array of positions [[x, y], ...]");
  std::vector<Vec2> pts;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2 p = position_at(v[k], source, fmt::format("{}[{}]", path, k));
    if (dedupe && !pts.empty() && pts.back().x == p.x && pts.back().y == p.y) {
      ++report.duplicate_points_removed;
      continue;
    }
    pts.push_back(p);
  }
  if (pts.size() < 2 ||
      (!dedupe && pts.size() == 2 && pts[0].x == pts[1].x && pts[0].y == pts[1].y))
    fail_at(source, path,
            fmt::format("expected at least two distinct positions, found {}", pts.size()));
  return pts;
}

// Domain from an area polygon: an axis-aligned rectangle, or a circle given exactly by the
// "circle": [cx, cy, r] property or approximated by a regular polygon (>= 16 vertices, all
// within 1 % of their mean distance from the centroid).
Domain domain_from_polygon(const json& ring, const json* props, const std::string& source,
                           const std::string& path, ImportReport& report) {
  if (props && props->is_object() && props->contains("circle")) {
    const json& c = (*props)["circle"];
    if (!c.is_array() || c.size() != 3)
      fail_at(source, path, "property \"circle\" must be [cx, cy, r]");
    const std::string cp = path + ".properties.circle";
    return Domain::circle({number_at(c[0], source, cp), number_at(c[1], source, cp)},
                          number_at(c[2], source, cp));
  }
  std::vector<Vec2> pts = line_at(ring, source, path, report);
  if (pts.size() > 2 && pts.front().x == pts.back().x && pts.front().y == pts.back().y)
    pts.pop_back();
  if (pts.size() == 4) {
    bool axis = true;
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec2 a = pts[k], b = pts[(k + 1) % 4];
      axis &= (a.x == b.x) != (a.y == b.y);
    }
    if (axis) {
      Box b;
      for (Vec2 p : pts) b.add(p);
      return Domain::rectangle(b.x0, b.y0, b.x1, b.y1);
    }
  }
  if (pts.size() >= 16) {
    Vec2 c;
    for (Vec2 p : pts) c = c + p;
    c = (1.0 / static_cast<double>(pts.size())) * c;
    double mean = 0.0, lo = 1e300, hi = 0.0;
    for (Vec2 p : pts) {
      const double r = norm(p - c);
      mean += r;
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
    mean /= static_cast<double>(pts.size());
    if (mean > 0.0 && hi - lo <= 0.01 * mean) return Domain::circle(c, mean);
  }
  fail_at(source, path,
          "the area polygon must be an axis-aligned rectangle or a regular polygon of at least 16 "
          "vertices approximating a circle (or carry the property \"circle\": [cx, cy, r])");
}

json domain_to_json(const Domain& d) {
  if (d.shape == Domain::Shape::rectangle)
    return json{{"shape", "rectangle"}, {"x0", d.x0}, {"y0", d.y0}, {"x1", d.x1}, {"y1", d.y1}};
  return json{{"shape", "circle"}, {"centre", {d.centre.x, d.centre.y}}, {"radius", d.radius}};
}

void check_keys(const json& obj, std::initializer_list<const char*> allowed,
                const std::string& source, const std::string& path) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (std::find_if(allowed.begin(), allowed.end(),
                     [&](const char* a) { return it.key() == a; }) == allowed.end()) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail_at(source, path + "." + it.key(), fmt::format("unknown key; expected one of {}", list));
    }
  }
}

void assign_missing_ids(FractureSet& set, const std::vector<bool>& has_id) {
  std::int64_t next = 0;
  for (std::size_t k = 0; k < set.fractures.size(); ++k)
    if (has_id[k]) next = std::max(next, set.fractures[k].id + 1);
  for (std::size_t k = 0; k < set.fractures.size(); ++k)
    if (!has_id[k]) set.fractures[k].id = next++;
}

FractureSet parse_geojson_value(const json& root, const std::string& source,
                                const ImportOptions& options, ImportReport& report) {
  FractureSet out;
  std::vector<bool> has_id;
  std::vector<std::pair<const json*, std::string>> features;  // feature, path
  if (!root.is_object() || !root.contains("type") || !root["type"].is_string())
    fail_at(source, "(root)", "expected a GeoJSON object with a \"type\"");
  const std::string type = root["type"];
  json wrapped;
  if (type == "FeatureCollection") {
    if (!root.contains("features") || !root["features"].is_array())
      fail_at(source, "features", "a FeatureCollection needs a \"features\" array");
    for (std::size_t k = 0; k < root["features"].size(); ++k)
      features.emplace_back(&root["features"][k], fmt::format("features[{}]", k));
  } else if (type == "Feature") {
    features.emplace_back(&root, "(root)");
  } else {
    wrapped = json{{"type", "Feature"}, {"geometry", root}, {"properties", json::object()}};
    features.emplace_back(&wrapped, "(root)");
  }
  bool have_area = false;
  for (const auto& [fp, path] : features) {
    const json& feat = *fp;
    ++report.records;
    try {
      if (!feat.is_object() || feat.value("type", "") != "Feature")
        fail_at(source, path, "expected a Feature object");
      const json* props = (feat.contains("properties") && feat["properties"].is_object())
                              ? &feat["properties"]
                              : nullptr;
      if (!feat.contains("geometry") || !feat["geometry"].is_object())
        fail_at(source, path + ".geometry", "expected a geometry object");
      const json& geom = feat["geometry"];
      const std::string gtype = geom.value("type", "");
      const std::string gpath = path + ".geometry.coordinates";
      if (!geom.contains("coordinates"))
        fail_at(source, path + ".geometry", "the geometry has no coordinates");
      const json& coords = geom["coordinates"];
      if (gtype == "Polygon") {
        if (have_area) fail_at(source, path, "a second area polygon; give at most one");
        if (!coords.is_array() || coords.empty())
          fail_at(source, gpath, "expected the rings of the polygon");
        out.domain = domain_from_polygon(coords[0], props, source, gpath + "[0]", report);
        have_area = true;
        continue;
      }
      std::vector<std::vector<Vec2>> lines;
      if (gtype == "LineString") {
        lines.push_back(line_at(coords, source, gpath, report));
      } else if (gtype == "MultiLineString") {
        if (!coords.is_array()) fail_at(source, gpath, "expected an array of line strings");
        for (std::size_t k = 0; k < coords.size(); ++k)
          lines.push_back(line_at(coords[k], source, fmt::format("{}[{}]", gpath, k), report));
      } else {
        fail_at(source, path + ".geometry.type",
                fmt::format("unsupported geometry type '{}': expected LineString, "
                            "MultiLineString, or Polygon (the mapped area)",
                            gtype));
      }
      Fracture proto;
      bool id_given = false;
      const json* idv = nullptr;
      if (props && props->contains("id"))
        idv = &(*props)["id"];
      else if (feat.contains("id") && feat["id"].is_number_integer())
        idv = &feat["id"];
      if (idv) {
        proto.id = integer_at(*idv, source, path + ".properties.id");
        id_given = true;
      }
      if (props) {
        if (props->contains("set")) {
          const std::int64_t s = integer_at((*props)["set"], source, path + ".properties.set");
          if (s < INT32_MIN || s > INT32_MAX)
            fail_at(source, path + ".properties.set", "out of range");
          proto.set = static_cast<std::int32_t>(s);
        }
        if (props->contains("aperture") && !(*props)["aperture"].is_null())
          proto.aperture = number_at((*props)["aperture"], source, path + ".properties.aperture");
        if (props->contains("name") && (*props)["name"].is_string()) proto.name = (*props)["name"];
      }
      for (std::size_t k = 0; k < lines.size(); ++k) {
        Fracture f = proto;
        f.points = std::move(lines[k]);
        out.fractures.push_back(std::move(f));
        has_id.push_back(id_given && k == 0);
      }
    } catch (const Error& e) {
      if (!options.skip_invalid) throw;
      report.note_skip(e.what());
    }
  }
  assign_missing_ids(out, has_id);
  return out;
}

}  // namespace

// Type errors of the JSON library (a string where an object was expected, ...) become
// demdfn::Error naming the file.
template <class F>
auto json_guard(const std::string& source, F f) {
  try {
    return f();
  } catch (const json::exception& e) {
    throw Error(fmt::format("{}: unexpected JSON structure: {}", source, e.what()));
  }
}

FractureSet parse_geojson(std::string_view text, const std::string& source,
                          const ImportOptions& options, ImportReport& report) {
  return json_guard(source, [&] {
    return parse_geojson_value(parse_or_throw(text, source), source, options, report);
  });
}

std::string format_geojson(const FractureSet& set) {
  json features = json::array();
  if (set.domain) {
    const Domain& d = *set.domain;
    json ring = json::array();
    json props = {{"role", "area"}};
    if (d.shape == Domain::Shape::rectangle) {
      ring = {{d.x0, d.y0}, {d.x1, d.y0}, {d.x1, d.y1}, {d.x0, d.y1}, {d.x0, d.y0}};
    } else {
      const int n = 128;
      for (int k = 0; k <= n; ++k) {
        const double a = 2.0 * std::numbers::pi * (k % n) / n;
        ring.push_back({d.centre.x + d.radius * std::cos(a), d.centre.y + d.radius * std::sin(a)});
      }
      props["circle"] = {d.centre.x, d.centre.y, d.radius};
    }
    features.push_back({{"type", "Feature"},
                        {"properties", props},
                        {"geometry", {{"type", "Polygon"}, {"coordinates", {ring}}}}});
  }
  for (const auto& f : set.fractures) {
    json coords = json::array();
    for (Vec2 p : f.points) coords.push_back({p.x, p.y});
    json props = {{"id", f.id}, {"set", f.set}};
    if (f.aperture) props["aperture"] = *f.aperture;
    if (!f.name.empty()) props["name"] = f.name;
    features.push_back({{"type", "Feature"},
                        {"properties", props},
                        {"geometry", {{"type", "LineString"}, {"coordinates", coords}}}});
  }
  return json{{"type", "FeatureCollection"}, {"features", features}}.dump(1) + "\n";
}

namespace {

FractureSet parse_json_value(const json& root, const std::string& source,
                             const ImportOptions& options, ImportReport& report) {
  if (root.is_object() && root.contains("type") &&
      (root["type"] == "FeatureCollection" || root["type"] == "Feature")) {
    report.format = FractureFormat::geojson;
    return parse_geojson_value(root, source, options, report);
  }
  if (!root.is_object()) fail_at(source, "(root)", "expected a JSON object");
  check_keys(root, {"format", "version", "domain", "fractures"}, source, "(root)");
  if (root.value("format", "") != "demdfn-fractures")
    fail_at(source, "format", "expected \"format\": \"demdfn-fractures\" (or a GeoJSON object)");
  if (!root.contains("version") || !root["version"].is_number_integer() || root["version"] != 1)
    fail_at(source, "version", "expected \"version\": 1");
  FractureSet out;
  if (root.contains("domain")) {
    const json& d = root["domain"];
    if (!d.is_object()) fail_at(source, "domain", "expected an object");
    const std::string shape = d.value("shape", "");
    if (shape == "rectangle") {
      check_keys(d, {"shape", "x0", "y0", "x1", "y1"}, source, "domain");
      for (const char* k : {"x0", "y0", "x1", "y1"})
        if (!d.contains(k)) fail_at(source, fmt::format("domain.{}", k), "missing");
      out.domain = Domain::rectangle(
          number_at(d["x0"], source, "domain.x0"), number_at(d["y0"], source, "domain.y0"),
          number_at(d["x1"], source, "domain.x1"), number_at(d["y1"], source, "domain.y1"));
    } else if (shape == "circle") {
      check_keys(d, {"shape", "centre", "radius"}, source, "domain");
      if (!d.contains("centre") || !d.contains("radius"))
        fail_at(source, "domain", "a circle needs \"centre\" and \"radius\"");
      out.domain = Domain::circle(position_at(d["centre"], source, "domain.centre"),
                                  number_at(d["radius"], source, "domain.radius"));
    } else {
      fail_at(source, "domain.shape", "expected \"rectangle\" or \"circle\"");
    }
  }
  if (!root.contains("fractures") || !root["fractures"].is_array())
    fail_at(source, "fractures", "expected an array of fractures");
  const json& arr = root["fractures"];
  for (std::size_t k = 0; k < arr.size(); ++k) {
    const std::string path = fmt::format("fractures[{}]", k);
    ++report.records;
    try {
      const json& f = arr[k];
      if (!f.is_object()) fail_at(source, path, "expected an object");
      check_keys(f, {"id", "set", "points", "aperture", "name"}, source, path);
      Fracture fr;
      if (!f.contains("id")) fail_at(source, path + ".id", "missing");
      fr.id = integer_at(f["id"], source, path + ".id");
      if (f.contains("set")) {
        const std::int64_t s = integer_at(f["set"], source, path + ".set");
        if (s < INT32_MIN || s > INT32_MAX) fail_at(source, path + ".set", "out of range");
        fr.set = static_cast<std::int32_t>(s);
      }
      if (!f.contains("points")) fail_at(source, path + ".points", "missing");
      fr.points = line_at(f["points"], source, path + ".points", report, false);
      if (f.contains("aperture"))
        fr.aperture = number_at(f["aperture"], source, path + ".aperture");
      if (f.contains("name")) {
        if (!f["name"].is_string()) fail_at(source, path + ".name", "expected a string");
        fr.name = f["name"];
      }
      out.fractures.push_back(std::move(fr));
    } catch (const Error& e) {
      if (!options.skip_invalid) throw;
      report.note_skip(e.what());
    }
  }
  return out;
}

}  // namespace

FractureSet parse_json(std::string_view text, const std::string& source,
                       const ImportOptions& options, ImportReport& report) {
  return json_guard(source, [&] {
    return parse_json_value(parse_or_throw(text, source), source, options, report);
  });
}

std::string format_json(const FractureSet& set) {
  json root = {{"format", "demdfn-fractures"}, {"version", 1}};
  if (set.domain) root["domain"] = domain_to_json(*set.domain);
  json arr = json::array();
  for (const auto& f : set.fractures) {
    json pts = json::array();
    for (Vec2 p : f.points) pts.push_back({p.x, p.y});
    json o = {{"id", f.id}, {"set", f.set}, {"points", pts}};
    if (f.aperture) o["aperture"] = *f.aperture;
    if (!f.name.empty()) o["name"] = f.name;
    arr.push_back(o);
  }
  root["fractures"] = arr;
  return root.dump(1) + "\n";
}

}  // namespace demdfn
