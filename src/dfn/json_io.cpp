// JSON fracture formats: GeoJSON (LineString / MultiLineString features, Polygon /
// MultiPolygon target area, features without a geometry skipped and counted, the legacy "crs"
// member QGIS and fractopo write) and demdfn's own lossless format:
//   {"format": "demdfn-fractures", "version": 1,
//    "domain": {"shape": "rectangle", "x0":..,"y0":..,"x1":..,"y1":..}
//            | {"shape": "circle", "centre": [cx, cy], "radius": r}
//            | {"shape": "polygon", "rings": [[[x, y], ...], ...]},   (optional)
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
#include "dfn/area_rings.hpp"
#include "dfn/domain_json.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/map_crs.hpp"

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

// The rings of a Polygon's coordinates (outer boundary, then holes).
void polygon_rings(const json& coords, const std::string& source, const std::string& path,
                   ImportReport& report, std::vector<std::vector<Vec2>>& rings) {
  if (!coords.is_array() || coords.empty())
    fail_at(source, path, "expected the rings of the polygon [[[x, y], ...], ...]");
  for (std::size_t k = 0; k < coords.size(); ++k) {
    const std::string rp = fmt::format("{}[{}]", path, k);
    std::vector<Vec2> ring = line_at(coords[k], source, rp, report);
    if (ring.size() > 2 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3)
      fail_at(source, rp,
              fmt::format("a ring needs at least three distinct positions, found {}", ring.size()));
    rings.push_back(std::move(ring));
  }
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

// Coordinates in metres: every point of the set and of its area times the CRS's factor.
void scale_to_metres(FractureSet& set, std::vector<std::vector<Vec2>>& rings, double to_metre) {
  if (to_metre == 1.0) return;
  for (auto& f : set.fractures)
    for (auto& p : f.points) p = to_metre * p;
  for (auto& ring : rings)
    for (auto& p : ring) p = to_metre * p;
}

// The legacy "crs" member ({"type": "name", "properties": {"name": "urn:ogc:def:crs:..."}}).
std::optional<MapCrs> geojson_crs(const json& root, const std::string& source) {
  if (!root.contains("crs") || root["crs"].is_null()) return std::nullopt;
  const json& c = root["crs"];
  if (!c.is_object() || !c.contains("properties") || !c["properties"].is_object() ||
      !c["properties"].contains("name") || !c["properties"]["name"].is_string())
    fail_at(source, "crs",
            "expected {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:...\"}}");
  return map_crs(c["properties"]["name"].get<std::string>(), source + ": crs");
}

// True for a geometry that RFC 7946 allows but that holds nothing: null, or no coordinates.
bool empty_geometry(const json& feat) {
  if (!feat.contains("geometry") || feat["geometry"].is_null()) return true;
  const json& g = feat["geometry"];
  return g.is_object() && g.contains("coordinates") && g["coordinates"].is_array() &&
         g["coordinates"].empty();
}

FractureSet parse_geojson_value(const json& root, const std::string& source,
                                const ImportOptions& options, ImportReport& report) {
  FractureSet out;
  std::vector<bool> has_id;
  std::vector<std::pair<const json*, std::string>> features;  // feature, path
  if (!root.is_object() || !root.contains("type") || !root["type"].is_string())
    fail_at(source, "(root)", "expected a GeoJSON object with a \"type\"");
  out.crs = geojson_crs(root, source);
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
  std::vector<std::vector<Vec2>> rings;
  const json* circle = nullptr;  // the area's "circle": [cx, cy, r] property
  std::size_t area_features = 0;
  for (const auto& [fp, path] : features) {
    const json& feat = *fp;
    ++report.records;
    try {
      if (!feat.is_object() || feat.value("type", "") != "Feature")
        fail_at(source, path, "expected a Feature object");
      if (empty_geometry(feat)) {
        ++report.null_geometries;
        continue;
      }
      const json* props = (feat.contains("properties") && feat["properties"].is_object())
                              ? &feat["properties"]
                              : nullptr;
      if (!feat["geometry"].is_object())
        fail_at(source, path + ".geometry", "expected a geometry object (or null)");
      const json& geom = feat["geometry"];
      const std::string gtype = geom.value("type", "");
      const std::string gpath = path + ".geometry.coordinates";
      if (!geom.contains("coordinates"))
        fail_at(source, path + ".geometry", "the geometry has no coordinates");
      const json& coords = geom["coordinates"];
      if (gtype == "Polygon" || gtype == "MultiPolygon") {
        if (gtype == "Polygon") {
          polygon_rings(coords, source, gpath, report, rings);
        } else {
          if (!coords.is_array()) fail_at(source, gpath, "expected an array of polygons");
          for (std::size_t k = 0; k < coords.size(); ++k)
            polygon_rings(coords[k], source, fmt::format("{}[{}]", gpath, k), report, rings);
        }
        if (props && props->contains("circle")) circle = &(*props)["circle"];
        ++area_features;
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
                            "MultiLineString, or Polygon / MultiPolygon (the target area)",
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
        report.fracture_sources.push_back(lines.size() == 1 ? path
                                                            : fmt::format("{}, part {}", path, k));
      }
    } catch (const Error& e) {
      if (!options.skip_invalid) throw;
      report.note_skip(e.what());
    }
  }
  assign_missing_ids(out, has_id);
  if (out.crs) scale_to_metres(out, rings, out.crs->to_metre);
  if (circle && area_features == 1) {
    const json& c = *circle;
    if (!c.is_array() || c.size() != 3)
      fail_at(source, "properties.circle", "property \"circle\" must be [cx, cy, r]");
    const std::string cp = "properties.circle";
    const double f = out.crs ? out.crs->to_metre : 1.0;
    out.domain = Domain::circle({f * number_at(c[0], source, cp), f * number_at(c[1], source, cp)},
                                f * number_at(c[2], source, cp));
  } else if (!rings.empty()) {
    try {
      out.domain = domain_from_rings(std::move(rings));
    } catch (const Error& e) {
      throw Error(fmt::format("{}: the target area: {}", source, e.what()));
    }
  }
  return out;
}

}  // namespace

json domain_to_json(const Domain& d) {
  switch (d.shape) {
    case Domain::Shape::rectangle:
      return json{{"shape", "rectangle"}, {"x0", d.x0}, {"y0", d.y0}, {"x1", d.x1}, {"y1", d.y1}};
    case Domain::Shape::circle:
      return json{{"shape", "circle"}, {"centre", {d.centre.x, d.centre.y}}, {"radius", d.radius}};
    case Domain::Shape::polygon:
      break;
  }
  json rings = json::array();
  for (const auto& ring : d.rings) {
    json r = json::array();
    for (Vec2 p : ring) r.push_back({p.x, p.y});
    rings.push_back(r);
  }
  return json{{"shape", "polygon"}, {"rings", rings}};
}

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
    json props = {{"role", "area"}};
    if (d.shape == Domain::Shape::circle) props["circle"] = {d.centre.x, d.centre.y, d.radius};
    json polygons = json::array();
    for (const auto& part : polygon_parts(d)) {
      json poly = json::array();
      for (const auto& ring : part) {
        json r = json::array();
        for (Vec2 p : ring) r.push_back({p.x, p.y});
        r.push_back({ring.front().x, ring.front().y});
        poly.push_back(r);
      }
      polygons.push_back(poly);
    }
    const json geometry = polygons.size() == 1
                              ? json{{"type", "Polygon"}, {"coordinates", polygons[0]}}
                              : json{{"type", "MultiPolygon"}, {"coordinates", polygons}};
    features.push_back({{"type", "Feature"}, {"properties", props}, {"geometry", geometry}});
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
  json root{{"type", "FeatureCollection"}};
  // The map's CRS, as QGIS and fractopo write it, when the coordinates are still in its unit.
  if (set.crs && set.crs->to_metre == 1.0 && !set.crs->authority.empty()) {
    std::string urn = set.crs->authority;
    const auto colon = urn.find(':');
    if (colon != std::string::npos)
      urn = "urn:ogc:def:crs:" + urn.substr(0, colon) + "::" + urn.substr(colon + 1);
    root["crs"] = {{"type", "name"}, {"properties", {{"name", urn}}}};
  }
  root["features"] = features;
  return root.dump(1) + "\n";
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
    } else if (shape == "polygon") {
      check_keys(d, {"shape", "rings"}, source, "domain");
      if (!d.contains("rings")) fail_at(source, "domain.rings", "missing");
      std::vector<std::vector<Vec2>> rings;
      polygon_rings(d["rings"], source, "domain.rings", report, rings);
      try {
        out.domain = Domain::polygon(std::move(rings));
      } catch (const Error& e) {
        fail_at(source, "domain.rings", e.what());
      }
    } else {
      fail_at(source, "domain.shape", "expected \"rectangle\", \"circle\" or \"polygon\"");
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
      report.fracture_sources.push_back(path);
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
