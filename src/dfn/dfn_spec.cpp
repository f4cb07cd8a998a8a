// [[dfn]] entries: TOML parsing with located messages, and building the fractures.
#include "dfn/dfn_spec.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "dfn/clip.hpp"
#include "dfn/dfn_spec_toml.hpp"
#include "dfn/text_input.hpp"
#include "dfn/toml_table_reader.hpp"

namespace demdfn {
namespace {

LengthDistribution parse_length(const toml::node& n, const TomlTableReader& parent,
                                std::string_view key) {
  if (n.is_number()) {
    const double v =
        n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
    if (!(v > 0.0) || !std::isfinite(v)) parent.fail_node(n, key, "a constant length must be > 0");
    return LengthDistribution::constant(v);
  }
  const toml::table* t = n.as_table();
  if (!t)
    parent.fail_node(n, key, "expected a number (constant length) or a table {distribution = ...}");
  TomlTableReader r(*t, parent.source(), fmt::format("{} {}", parent.prefix(), key));
  const auto dist = r.string("distribution");
  if (!dist)
    r.fail_table(
        "missing key 'distribution' (constant, uniform, exponential, lognormal, power_law)");
  LengthDistribution d;
  try {
    d.kind = parse_length_kind(*dist);
  } catch (const Error& e) {
    r.fail("distribution", e.what());
  }
  using K = LengthDistribution::Kind;
  switch (d.kind) {
    case K::constant:
      r.only({"distribution", "value"});
      d.value = r.number_required("value", "the constant length");
      break;
    case K::uniform:
      r.only({"distribution", "min", "max"});
      d.min = r.number_required("min", "smallest length");
      d.max = r.number_required("max", "largest length");
      break;
    case K::exponential:
      r.only({"distribution", "mean", "min", "max"});
      d.mean = r.number_required("mean", "mean length");
      d.min = r.number("min").value_or(0.0);
      d.max = r.number("max").value_or(0.0);
      break;
    case K::lognormal:
      r.only({"distribution", "mean", "sd", "min", "max"});
      d.mean = r.number_required("mean", "mean length");
      d.sd = r.number_required("sd", "standard deviation of the length");
      d.min = r.number("min").value_or(0.0);
      d.max = r.number("max").value_or(0.0);
      break;
    case K::power_law:
      r.only({"distribution", "exponent", "min", "max"});
      d.exponent = r.number_required("exponent", "a in density ~ L^-a");
      d.min = r.number_required("min", "smallest length");
      d.max = r.number_required("max", "largest length");
      break;
  }
  try {
    d.validate("length");
  } catch (const Error& e) {
    r.fail_table(e.what());
  }
  return d;
}

OrientationDistribution parse_orientation(const toml::table& t, const TomlTableReader& parent,
                                          std::string_view key) {
  TomlTableReader r(t, parent.source(), fmt::format("{} {}", parent.prefix(), key));
  const auto dist = r.string("distribution");
  if (!dist) r.fail_table("missing key 'distribution' (constant, uniform, von_mises)");
  OrientationDistribution o;
  try {
    o.kind = parse_orientation_kind(*dist);
  } catch (const Error& e) {
    r.fail("distribution", e.what());
  }
  using K = OrientationDistribution::Kind;
  switch (o.kind) {
    case K::constant:
      r.only({"distribution", "dip"});
      o.mean_deg = r.number_required("dip", "dip angle in degrees");
      break;
    case K::uniform:
      r.only({"distribution", "min", "max"});
      o.min_deg = r.number("min").value_or(0.0);
      o.max_deg = r.number("max").value_or(180.0);
      break;
    case K::von_mises:
      r.only({"distribution", "mean", "kappa"});
      o.mean_deg = r.number_required("mean", "mean dip in degrees");
      o.kappa = r.number_required("kappa", "concentration, >= 0");
      break;
  }
  try {
    o.validate("orientation");
  } catch (const Error& e) {
    r.fail_table(e.what());
  }
  return o;
}

std::string resolve_path(const std::string& path, const std::string& source) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_absolute() || source.empty()) return path;
  const fs::path base = fs::path(source).parent_path();
  return base.empty() ? path : (base / p).string();
}

void parse_baecher(const TomlTableReader& r, DfnSpec& spec) {
  BaecherParams& b = spec.baecher;
  int stops = 0;
  for (const char* k : {"count", "intensity", "p20", "p21"}) stops += r.has(k);
  if (stops != 1)
    r.fail_table(fmt::format("give exactly one of count, intensity, p20, p21 (found {})", stops));
  if (const auto c = r.integer("count")) {
    if (*c < 1) r.fail("count", "must be >= 1");
    b.stop = BaecherParams::Stop::count;
    b.count = static_cast<std::uint64_t>(*c);
  } else if (const auto i = r.positive("intensity")) {
    b.stop = BaecherParams::Stop::poisson;
    b.intensity = *i;
  } else if (const auto p = r.positive("p20")) {
    b.stop = BaecherParams::Stop::p20;
    b.target = *p;
  } else if (const auto q = r.positive("p21")) {
    b.stop = BaecherParams::Stop::p21;
    b.target = *q;
  }
  if (const auto s = r.integer("seed")) {
    if (*s < 0) r.fail("seed", "must be >= 0");
    b.seed = static_cast<std::uint64_t>(*s);
  }
  if (const toml::node* n = r.node("length"))
    b.length = parse_length(*n, r, "length");
  else
    r.fail_table("missing key 'length' (a number, or a table {distribution = ...})");
  if (r.has("orientation") && r.has("sets"))
    r.fail("sets", "give either an orientation table or [[dfn.sets]], not both");
  if (const toml::table* o = r.table("orientation")) {
    OrientationSet s;
    s.orientation = parse_orientation(*o, r, "orientation");
    b.sets.push_back(s);
  }
  if (const toml::node* n = r.node("sets")) {
    const toml::array* arr = n->as_array();
    if (!arr || arr->empty()) r.fail_node(*n, "sets", "expected one or more [[dfn.sets]] tables");
    for (std::size_t k = 0; k < arr->size(); ++k) {
      const toml::table* t = (*arr)[k].as_table();
      if (!t) r.fail_node((*arr)[k], "sets", "expected a table");
      TomlTableReader sr(*t, r.source(), fmt::format("{} sets[{}]", r.prefix(), k));
      sr.only({"weight", "id", "orientation", "length"});
      OrientationSet s;
      if (const auto w = sr.non_negative("weight")) s.weight = *w;
      if (const auto id = sr.integer("id")) {
        if (*id < INT32_MIN || *id > INT32_MAX) sr.fail("id", "out of the 32-bit range");
        s.id = static_cast<std::int32_t>(*id);
      }
      if (const toml::table* o = sr.table("orientation"))
        s.orientation = parse_orientation(*o, sr, "orientation");
      else
        sr.fail_table("missing key 'orientation' (a table {distribution = ...})");
      if (const toml::node* ln = sr.node("length")) s.length = parse_length(*ln, sr, "length");
      b.sets.push_back(s);
    }
  }
  if (const auto t = r.boolean("truncate")) b.truncate = *t;
  if (const auto m = r.non_negative("margin")) b.margin = *m;
  if (const auto m = r.integer("max_fractures")) {
    if (*m < 1) r.fail("max_fractures", "must be >= 1");
    b.max_fractures = static_cast<std::uint64_t>(*m);
  }
  try {
    b.validate("entry");
  } catch (const Error& e) {
    r.fail_table(e.what());
  }
}

// The keys of kind = "image" that are pipeline settings, in the order of the pipeline.
const std::vector<std::string_view>& image_setting_keys() {
  static const std::vector<std::string_view> keys = {"preset",
                                                     "grey",
                                                     "stretch",
                                                     "smooth",
                                                     "background_median",
                                                     "threshold",
                                                     "fractures",
                                                     "adaptive_block",
                                                     "adaptive_offset",
                                                     "ridge",
                                                     "close",
                                                     "fill_holes",
                                                     "max_width",
                                                     "min_component",
                                                     "thinning",
                                                     "spur",
                                                     "junction_merge",
                                                     "bridge",
                                                     "join",
                                                     "join_angle",
                                                     "tolerance",
                                                     "min_length",
                                                     "crop",
                                                     "disc",
                                                     "pixel_size",
                                                     "width",
                                                     "offset"};
  return keys;
}

// Shapes and types of a kind = "image" entry, and the rules between its keys. The values
// themselves (names, ranges) are the image pipeline's to check: imaging/image_settings.hpp.
void parse_image(const TomlTableReader& r, DfnSpec& spec, const std::string& source) {
  DfnImageSource& im = spec.image;
  ImageSettings& s = im.settings;
  const auto p = r.string("path");
  if (!p || p->empty()) r.fail_table("missing key 'path' (the image: PNG, TIFF or JPEG)");
  im.path = resolve_path(*p, source);
  s.preset = r.string("preset");
  s.grey = r.string("grey");
  s.stretch = r.boolean("stretch");
  s.smooth = r.number("smooth");
  s.background_median = r.integer("background_median");
  if (const toml::node* n = r.node("threshold")) {
    if (const auto* t = n->as_string())
      s.threshold = t->get();
    else if (n->is_number())
      s.threshold = fmt::format("{}", *r.number("threshold"));
    else
      r.fail_node(*n, "threshold", "expected \"otsu\", \"adaptive\" or a grey level 0..255");
  }
  s.fractures = r.string("fractures");
  s.adaptive_block = r.integer("adaptive_block");
  s.adaptive_offset = r.number("adaptive_offset");
  s.ridge = r.number("ridge");
  s.close = r.integer("close");
  s.fill_holes = r.integer("fill_holes");
  s.max_width = r.integer("max_width");
  s.min_component = r.integer("min_component");
  s.thinning = r.string("thinning");
  s.spur = r.number("spur");
  s.junction_merge = r.number("junction_merge");
  s.bridge = r.number("bridge");
  s.join = r.boolean("join");
  s.join_angle = r.number("join_angle");
  s.tolerance = r.number("tolerance");
  s.min_length = r.number("min_length");
  if (r.has("crop") && r.has("disc")) r.fail("disc", "give either crop or disc, not both");
  if (const auto c = r.numbers("crop", 4, "[x0, y0, x1, y1] (px, y down)"))
    s.crop = std::array<double, 4>{(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
  if (const auto d = r.numbers("disc", 3, "[cx, cy, r] (px, y down)"))
    s.disc = std::array<double, 3>{(*d)[0], (*d)[1], (*d)[2]};
  if (r.has("pixel_size") && r.has("width"))
    r.fail("width", "give either pixel_size or width, not both");
  s.pixel_size = r.positive("pixel_size");
  s.width = r.positive("width");
  s.offset = r.point("offset");
  const bool scaled = s.pixel_size || s.width;
  const auto fit = r.boolean("fit");
  if (fit && *fit && scaled)
    r.fail("fit",
           fmt::format("fit = true scales the image to the sample; {} gives the scale instead: "
                       "give one of them",
                       s.pixel_size ? "pixel_size" : "width"));
  if (fit && !*fit && !scaled)
    r.fail("fit", "fit = false needs the scale: give pixel_size (m per pixel) or width (m)");
  im.fit = !scaled;
  im.pictures = r.boolean("pictures").value_or(true);
}

// Explains a key of kind = "image" written as on the command line.
std::string image_key_hint(std::string_view key) {
  std::string underscored(key);
  std::replace(underscored.begin(), underscored.end(), '-', '_');
  const auto& keys = image_setting_keys();
  if (underscored != key && std::find(keys.begin(), keys.end(), underscored) != keys.end())
    return fmt::format("unknown key; TOML keys use '_' where the command line uses '-': write {}",
                       underscored);
  if (key == "no_join" || key == "no-join") return "unknown key; write join = false";
  return {};
}

}  // namespace

const char* to_string(DfnSpec::Kind kind) {
  switch (kind) {
    case DfnSpec::Kind::single:
      return "single";
    case DfnSpec::Kind::double_cracks:
      return "double";
    case DfnSpec::Kind::baecher:
      return "baecher";
    case DfnSpec::Kind::file:
      return "file";
    case DfnSpec::Kind::list:
      return "list";
    case DfnSpec::Kind::image:
      return "image";
  }
  return "unknown";
}

DfnSpec parse_dfn_spec(const toml::table& entry, const std::string& source) {
  TomlTableReader r(entry, source, "[[dfn]]");
  DfnSpec spec;
  spec.source = source;
  spec.line = r.line();
  const auto kind = r.string("kind");
  if (!kind) r.fail_table("missing key 'kind' (single, double, baecher, file, list or image)");
  if (*kind == "single")
    spec.kind = DfnSpec::Kind::single;
  else if (*kind == "double")
    spec.kind = DfnSpec::Kind::double_cracks;
  else if (*kind == "baecher")
    spec.kind = DfnSpec::Kind::baecher;
  else if (*kind == "file")
    spec.kind = DfnSpec::Kind::file;
  else if (*kind == "list")
    spec.kind = DfnSpec::Kind::list;
  else if (*kind == "image")
    spec.kind = DfnSpec::Kind::image;
  else
    r.fail("kind",
           fmt::format("unknown kind '{}': expected single, double, baecher, file, list or image",
                       *kind));

  std::vector<std::string_view> allowed = {"kind", "set", "aperture", "name"};
  auto add = [&](std::initializer_list<std::string_view> keys) {
    allowed.insert(allowed.end(), keys.begin(), keys.end());
  };
  if (const auto s = r.integer("set")) {
    if (*s < INT32_MIN || *s > INT32_MAX) r.fail("set", "out of the 32-bit range");
    spec.set = static_cast<std::int32_t>(*s);
  }
  if (const auto a = r.non_negative("aperture")) spec.aperture = *a;
  if (const auto n = r.string("name")) spec.name = *n;

  switch (spec.kind) {
    case DfnSpec::Kind::single: {
      add({"length", "dip", "centre", "clip"});
      r.only(allowed);
      spec.single.length = r.number_required("length", "crack length");
      if (!(spec.single.length > 0.0)) r.fail("length", "must be > 0");
      spec.single.dip_deg = r.number("dip").value_or(0.0);
      spec.single.centre = r.point("centre");
      break;
    }
    case DfnSpec::Kind::double_cracks: {
      DoubleCrackParams& d = spec.double_cracks;
      const auto arr = r.string("arrangement");
      if (!arr) r.fail_table("missing key 'arrangement' (distant, collinear or stacked)");
      try {
        d.arrangement = parse_double_arrangement(*arr);
      } catch (const Error& e) {
        r.fail("arrangement", e.what());
      }
      add({"arrangement", "length", "dip", "centre", "clip"});
      switch (d.arrangement) {
        case DoubleArrangement::collinear:
          add({"gap"});
          break;
        case DoubleArrangement::stacked:
          add({"spacing", "offset"});
          break;
        case DoubleArrangement::distant:
          add({"normal_separation", "along_separation"});
          break;
      }
      r.only(allowed, [&](std::string_view key) -> std::string {
        if (key == "gap") return "applies to arrangement = \"collinear\" only";
        if (key == "spacing" || key == "offset") return "applies to arrangement = \"stacked\" only";
        if (key == "normal_separation" || key == "along_separation")
          return "applies to arrangement = \"distant\" only";
        return {};
      });
      d.length = r.number_required("length", "length of each crack");
      if (!(d.length > 0.0)) r.fail("length", "must be > 0");
      d.dip_deg = r.number("dip").value_or(0.0);
      d.centre = r.point("centre");
      d.gap = r.non_negative("gap");
      d.spacing = r.positive("spacing");
      d.offset = r.number("offset");
      if (d.offset && !(std::abs(*d.offset) < d.length))
        r.fail("offset",
               "must be smaller than the crack length in magnitude (the cracks must "
               "overlap in projection)");
      d.normal_separation = r.non_negative("normal_separation");
      d.along_separation = r.non_negative("along_separation");
      break;
    }
    case DfnSpec::Kind::baecher:
      add({"count", "intensity", "p20", "p21", "seed", "length", "orientation", "sets", "truncate",
           "margin", "max_fractures"});
      r.only(allowed, [](std::string_view key) -> std::string {
        if (key == "clip") return "baecher fractures are truncated by 'truncate' (default true)";
        return {};
      });
      parse_baecher(r, spec);
      break;
    case DfnSpec::Kind::file: {
      add({"path", "format", "scale", "offset", "fit", "flip_y", "skip_invalid", "clip"});
      r.only(allowed);
      const auto p = r.string("path");
      if (!p || p->empty()) r.fail_table("missing key 'path' (the fracture file)");
      spec.file.path = resolve_path(*p, source);
      if (const auto f = r.string("format")) {
        try {
          spec.file.format = parse_fracture_format(*f);
        } catch (const Error& e) {
          r.fail("format", e.what());
        }
        if (*spec.file.format == FractureFormat::vtp) r.fail("format", "vtp files cannot be read");
      }
      if (r.has("scale") && r.has("fit")) r.fail("fit", "give either scale or fit, not both");
      spec.file.transform.scale = r.positive("scale");
      if (const auto o = r.point("offset")) spec.file.transform.offset = *o;
      if (const auto f = r.numbers("fit", 2, "[W, H]")) {
        if (!((*f)[0] > 0.0) || !((*f)[1] > 0.0)) r.fail("fit", "W and H must be > 0");
        spec.file.transform.fit = std::array<double, 2>{(*f)[0], (*f)[1]};
      }
      if (const toml::node* n = r.node("flip_y")) {
        if (const auto b = n->as_boolean()) {
          spec.file.flip = b->get() ? FlipY::yes : FlipY::no;
        } else if (const auto v = n->as_string()) {
          try {
            spec.file.flip = parse_flip_y(v->get());
          } catch (const Error& e) {
            r.fail("flip_y", e.what());
          }
        } else {
          r.fail_node(*n, "flip_y", "expected \"auto\", \"yes\", \"no\" (or true / false)");
        }
      }
      spec.file.skip_invalid = r.boolean("skip_invalid").value_or(false);
      break;
    }
    case DfnSpec::Kind::image: {
      add({"path"});
      allowed.insert(allowed.end(), image_setting_keys().begin(), image_setting_keys().end());
      add({"fit", "pictures", "clip"});
      r.only(allowed, image_key_hint);
      parse_image(r, spec, source);
      break;
    }
    case DfnSpec::Kind::list: {
      add({"segments", "clip"});
      r.only(allowed);
      const toml::node* n = r.node("segments");
      if (!n) r.fail_table("missing key 'segments' ([[x1, y1, x2, y2], ...])");
      const toml::array* arr = n->as_array();
      if (!arr || arr->empty()) r.fail_node(*n, "segments", "expected [[x1, y1, x2, y2], ...]");
      for (const toml::node& e : *arr) {
        const toml::array* s = e.as_array();
        if (!s || s->size() != 4) r.fail_node(e, "segments", "each segment is [x1, y1, x2, y2]");
        const auto v = r.array_numbers(*s, "segments", "[x1, y1, x2, y2]");
        if (v[0] == v[2] && v[1] == v[3]) r.fail_node(e, "segments", "segment has zero length");
        spec.segments.push_back({v[0], v[1], v[2], v[3]});
      }
      break;
    }
  }
  spec.clip = r.boolean("clip").value_or(false);
  return spec;
}

Domain parse_domain_table(const toml::table& table, const std::string& source) {
  TomlTableReader r(table, source, "[domain]");
  r.only({"rectangle", "circle"});
  if (r.has("rectangle") == r.has("circle"))
    r.fail_table("give exactly one of rectangle = [x0, y0, x1, y1] or circle = [cx, cy, r]");
  try {
    if (const auto v = r.numbers("rectangle", 4, "[x0, y0, x1, y1]"))
      return Domain::rectangle((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
    const auto c = r.numbers("circle", 3, "[cx, cy, r]");
    return Domain::circle({(*c)[0], (*c)[1]}, (*c)[2]);
  } catch (const Error& e) {
    r.fail(r.has("rectangle") ? "rectangle" : "circle", e.what());
  }
}

namespace {

toml::table parse_toml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw Error(fmt::format("{}: line {}, column {}: invalid TOML: {}", source, b.line, b.column,
                            e.description()));
  }
}

}  // namespace

DfnSpec parse_dfn_spec_string(std::string_view toml_text, const std::string& source) {
  const toml::table t = parse_toml(toml_text, source);
  return parse_dfn_spec(t, source);
}

DfnSpecFile parse_dfn_spec_document(std::string_view toml_text, const std::string& source) {
  const toml::table t = parse_toml(toml_text, source);
  TomlTableReader r(t, source, "spec file");
  r.only({"domain", "dfn"});
  DfnSpecFile out;
  out.source = source;
  if (const toml::table* d = r.table("domain")) out.domain = parse_domain_table(*d, source);
  const toml::node* n = r.node("dfn");
  if (!n) r.fail_table("no [[dfn]] entry: add at least one [[dfn]] table with a kind");
  const toml::array* arr = n->as_array();
  if (!arr) r.fail_node(*n, "dfn", "expected [[dfn]] tables (an array of tables)");
  for (const toml::node& e : *arr) {
    const toml::table* et = e.as_table();
    if (!et) r.fail_node(e, "dfn", "expected a table");
    out.entries.push_back(parse_dfn_spec(*et, source));
  }
  if (out.entries.empty()) r.fail_table("no [[dfn]] entry");
  return out;
}

DfnSpecFile parse_dfn_spec_file(const std::string& path) {
  const std::string text = read_text_file(path);
  return parse_dfn_spec_document(text, path);
}

FractureSet build_fractures(const DfnSpec& spec, const Domain& domain, std::int64_t first_id,
                            const ImageFractureBuilder& images) {
  const std::string where = fmt::format("{}: line {}: [[dfn]] kind = \"{}\"", spec.source,
                                        spec.line, to_string(spec.kind));
  FractureSet set;
  try {
    switch (spec.kind) {
      case DfnSpec::Kind::single:
        set = single_crack(spec.single, domain, first_id, spec.set);
        break;
      case DfnSpec::Kind::double_cracks:
        set = double_cracks(spec.double_cracks, domain, first_id, spec.set);
        break;
      case DfnSpec::Kind::list:
        set = explicit_segments(spec.segments, first_id, spec.set);
        set.domain = domain;
        break;
      case DfnSpec::Kind::baecher: {
        set = generate_baecher(spec.baecher, domain);
        for (auto& f : set.fractures) f.id += first_id;
        break;
      }
      case DfnSpec::Kind::file: {
        ImportOptions opt;
        opt.skip_invalid = spec.file.skip_invalid;
        set = read_fractures(spec.file.path, spec.file.format, opt);
        CoordinateTransform t = spec.file.transform;
        t.flip_y = flips(spec.file.flip, set);
        set = transform_fractures(set, t);
        std::int64_t k = first_id;
        for (auto& f : set.fractures) f.id = k++;
        if (!set.domain) set.domain = domain;
        break;
      }
      case DfnSpec::Kind::image: {
        if (!images)
          throw Error(
              "image entries are built by the image pipeline: use them in a run "
              "configuration, or extract the traces with `demdfn dfn from-image`");
        set = images(spec, domain);
        std::int64_t k = first_id;
        for (auto& f : set.fractures) {
          f.id = k++;
          f.set = spec.set;
        }
        if (!set.domain) set.domain = domain;
        break;
      }
    }
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", where, e.what()));
  }
  for (auto& f : set.fractures) {
    if (spec.aperture) f.aperture = spec.aperture;
    if (!spec.name.empty()) f.name = spec.name;
  }
  if (spec.clip && spec.kind != DfnSpec::Kind::baecher) {
    set = clip_to_domain(set, domain);
    if (set.fractures.empty())
      throw Error(fmt::format("{}: no fracture reaches into the domain ({}) after clipping", where,
                              domain.describe()));
  }
  return set;
}

FractureSet build_fractures(const std::vector<DfnSpec>& specs, const Domain& domain,
                            const ImageFractureBuilder& images) {
  FractureSet all;
  all.domain = domain;
  std::int64_t next = 0;
  for (const auto& s : specs) {
    FractureSet part = build_fractures(s, domain, next, images);
    for (const auto& f : part.fractures) next = std::max(next, f.id + 1);
    all.fractures.insert(all.fractures.end(), part.fractures.begin(), part.fractures.end());
  }
  return all;
}

}  // namespace demdfn
