// The descriptor tables of [[dfn]] entries (typed dfn/dfn_spec.hpp's DfnSpec): the keys of
// every kind, the nested length and orientation tables and the sets of a Baecher entry, and
// the rules reading enforces between them. The pipeline settings of kind = "image" are
// checked by the image pipeline's own rules (imaging/image_settings.hpp) in the validator.
#include "config/dfn_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "config/keys.hpp"
#include "config/section_io.hpp"

namespace demdfn {
namespace {

using D = NumberDomain;
using Kind = DfnSpec::Kind;

bool has(const std::vector<std::string>& given, std::string_view key) {
  return std::find(given.begin(), given.end(), key) != given.end();
}

std::function<bool(const DfnSpec&)> kinds(std::initializer_list<Kind> list) {
  std::vector<Kind> k(list);
  return [k](const DfnSpec& s) { return std::find(k.begin(), k.end(), s.kind) != k.end(); };
}

std::function<bool(const DfnSpec&)> arrangement(DoubleArrangement a) {
  return [a](const DfnSpec& s) {
    return s.kind == Kind::double_cracks && s.double_cracks.arrangement == a;
  };
}

template <class S, class Applies>
Key<S> with(Key<S> key, Applies applies, std::string applies_doc) {
  key.applies = std::move(applies);
  key.applies_doc = std::move(applies_doc);
  return key;
}

template <class S>
Key<S> required(Key<S> key, std::string what) {
  key.required = true;
  key.required_what = std::move(what);
  return key;
}

}  // namespace

std::string config_path(const std::string& path, const std::string& source) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (!p.is_absolute() && !source.empty()) {
    const fs::path base = fs::path(source).parent_path();
    if (!base.empty()) p = base / p;
  }
  std::error_code ec;
  const fs::path absolute = fs::absolute(p, ec);
  return ec ? p.string() : absolute.lexically_normal().string();
}

namespace {

// ---- length distributions and orientations ----------------------------------------------

using LK = LengthDistribution::Kind;

// The domains of a nested table's keys, checked as the table is read, before the
// distribution's own rules (which take them for granted), with the validator's message.
template <class S>
void check_table_domains(const Section<S>& section, const S& s, const KeyReader& r) {
  check_section(section, s, r.path(), KeyChecker(r.source(), r.locations()));
}

std::function<bool(const LengthDistribution&)> lengths(std::initializer_list<LK> list) {
  std::vector<LK> k(list);
  return
      [k](const LengthDistribution& d) { return std::find(k.begin(), k.end(), d.kind) != k.end(); };
}

const Section<LengthDistribution>& length_section() {
  static const Section<LengthDistribution> section = [] {
    using S = LengthDistribution;
    Section<S> sec{"length"};
    sec.doc = "A number for a constant length, or a table of the distribution.";
    std::vector<LK> all{LK::constant, LK::uniform, LK::exponential, LK::lognormal, LK::power_law};
    sec.keys = {
        required(choice_key<S>("distribution", &S::kind, all,
                               [](LK k) { return std::string(to_string(k)); }, {}),
                 "constant, uniform, exponential, lognormal, power_law"),
        required(with(number_key<S>("value", &S::value, D::positive(), {.unit = "m"}),
                      lengths({LK::constant}), "distribution = \"constant\""),
                 "the constant length"),
        with(number_key<S>(
                 "min", &S::min, D::non_negative(),
                 {.unit = "m", .doc = "smallest length (exponential, lognormal: 0 = none)"}),
             lengths({LK::uniform, LK::exponential, LK::lognormal, LK::power_law}),
             "distribution = \"uniform\", \"exponential\", \"lognormal\" or \"power_law\""),
        with(number_key<S>(
                 "max", &S::max, D::non_negative(),
                 {.unit = "m", .doc = "largest length (exponential, lognormal: 0 = none)"}),
             lengths({LK::uniform, LK::exponential, LK::lognormal, LK::power_law}),
             "distribution = \"uniform\", \"exponential\", \"lognormal\" or \"power_law\""),
        required(with(number_key<S>("mean", &S::mean, D::positive(), {.unit = "m"}),
                      lengths({LK::exponential, LK::lognormal}),
                      "distribution = \"exponential\" or \"lognormal\""),
                 "mean length"),
        required(with(number_key<S>("sd", &S::sd, D::positive(), {.unit = "m"}),
                      lengths({LK::lognormal}), "distribution = \"lognormal\""),
                 "standard deviation of the length"),
        required(with(number_key<S>("exponent", &S::exponent, D::finite(),
                                    {.doc = "a in density ~ L^-a", .what = "exponent a of L^-a"}),
                      lengths({LK::power_law}), "distribution = \"power_law\""),
                 "a in density ~ L^-a"),
    };
    // Uniform and power-law ranges are required; the truncation of the others is optional.
    sec.finish = [](S& d, const std::vector<std::string>& given, KeyReader& r) {
      if (d.kind == LK::uniform || d.kind == LK::power_law) {
        if (!has(given, "min")) r.missing("min", "smallest length");
        if (!has(given, "max")) r.missing("max", "largest length");
      }
      check_table_domains(length_section(), d, r);
      try {
        d.validate("length");
      } catch (const Error& e) {
        r.fail_table("", e.what());
      }
    };
    return sec;
  }();
  return section;
}

using OK = OrientationDistribution::Kind;

const Section<OrientationDistribution>& orientation_section() {
  static const Section<OrientationDistribution> section = [] {
    using S = OrientationDistribution;
    Section<S> sec{"orientation"};
    auto only = [](OK k) { return [k](const S& o) { return o.kind == k; }; };
    sec.keys = {
        required(choice_key<S>("distribution", &S::kind,
                               std::vector{OK::constant, OK::uniform, OK::von_mises},
                               [](OK k) { return std::string(to_string(k)); }, {}),
                 "constant, uniform, von_mises"),
        required(with(number_key<S>("dip", &S::mean_deg, D::finite(), {.unit = "degrees"}),
                      only(OK::constant), "distribution = \"constant\""),
                 "dip angle in degrees"),
        with(number_key<S>("min", &S::min_deg, D::finite(), {.unit = "degrees"}), only(OK::uniform),
             "distribution = \"uniform\""),
        with(number_key<S>("max", &S::max_deg, D::finite(), {.unit = "degrees"}), only(OK::uniform),
             "distribution = \"uniform\""),
        required(with(number_key<S>("mean", &S::mean_deg, D::finite(), {.unit = "degrees"}),
                      only(OK::von_mises), "distribution = \"von_mises\""),
                 "mean dip in degrees"),
        required(with(number_key<S>("kappa", &S::kappa, D::non_negative(),
                                    {.doc = "concentration", .what = "von Mises concentration"}),
                      only(OK::von_mises), "distribution = \"von_mises\""),
                 "concentration, " + D::non_negative().text()),
    };
    sec.finish = [](S& o, const std::vector<std::string>&, KeyReader& r) {
      check_table_domains(orientation_section(), o, r);
      try {
        o.validate("orientation");
      } catch (const Error& e) {
        r.fail_table("", e.what());
      }
    };
    return sec;
  }();
  return section;
}

// `length`: a number (a constant length) or a table.
LengthDistribution read_length(const ConfigValue& v, const KeyReader& parent,
                               std::string_view key) {
  if (v.is_number()) return LengthDistribution::constant(parent.number(v, key));
  if (!v.is_table())
    parent.fail(v, key, "expected a number (constant length) or a table {distribution = ...}");
  LengthDistribution d;
  read_section(length_section(), parent.nested(&v, parent.full(key)), d);
  return d;
}

ConfigValue length_value(const LengthDistribution& d) {
  if (d.kind == LK::constant) return ConfigValue::of(d.value);
  ConfigValue t = ConfigValue::table();
  for (const Key<LengthDistribution>& k : length_section().keys)
    if (k.applies_to(d))
      if (auto v = k.get(d)) t.set(k.name, *v);
  return t;
}

OrientationDistribution read_orientation(const ConfigValue& v, const KeyReader& parent,
                                         std::string_view key) {
  if (!v.is_table()) parent.fail(v, key, fmt::format("expected a table, got {}", describe(v)));
  OrientationDistribution o;
  read_section(orientation_section(), parent.nested(&v, parent.full(key)), o);
  return o;
}

ConfigValue orientation_value(const OrientationDistribution& o) {
  ConfigValue t = ConfigValue::table();
  for (const Key<OrientationDistribution>& k : orientation_section().keys)
    if (k.applies_to(o))
      if (auto v = k.get(o)) t.set(k.name, *v);
  return t;
}

// The domains of a length read from the key `parent`.length: a number is the constant's value.
void check_length(const LengthDistribution& d, const std::string& parent, const KeyChecker& c) {
  if (d.kind != LK::constant) return check_section(length_section(), d, parent + ".length", c);
  for (const Key<LengthDistribution>& k : length_section().keys)
    if (k.name == "value")
      c.check_value("length", parent, KeyType::number, k.domain, {}, {}, {}, k.message_what(),
                    ConfigValue::of(d.value));
}

const Section<OrientationSet>& set_section() {
  static const Section<OrientationSet> section = [] {
    using S = OrientationSet;
    Section<S> sec{"sets", true};
    Key<S> orientation;
    orientation.name = "orientation";
    orientation.type = KeyType::table;
    orientation.doc = "as the entry's `orientation`";
    orientation.required = true;
    orientation.required_what = "a table {distribution = ...}";
    orientation.read = [](S& set, const ConfigValue& v, KeyReader& r) {
      set.orientation = read_orientation(v, r, "orientation");
    };
    orientation.get = [](const S& set) -> std::optional<ConfigValue> {
      return orientation_value(set.orientation);
    };
    Key<S> length;
    length.name = "length";
    length.type = KeyType::table;
    length.doc = "as the entry's `length`";
    length.absent = "the entry's length";
    length.read = [](S& set, const ConfigValue& v, KeyReader& r) {
      set.length = read_length(v, r, "length");
    };
    length.get = [](const S& set) -> std::optional<ConfigValue> {
      if (!set.length) return std::nullopt;
      return length_value(*set.length);
    };
    Key<S> id;
    id.name = "id";
    id.type = KeyType::int32;
    id.doc = "the set id of its fractures";
    id.absent = "the index of the set";
    id.read = [](S& set, const ConfigValue& v, KeyReader& r) { set.id = r.int32(v, "id"); };
    id.get = [](const S& set) -> std::optional<ConfigValue> {
      if (!set.id) return std::nullopt;
      return ConfigValue::of(static_cast<std::int64_t>(*set.id));
    };
    sec.keys = {number_key<S>("weight", &S::weight, D::non_negative(),
                              {.doc = "relative proportion of the fractures in this set"}),
                id, orientation, length};
    sec.check_nested = [](const S& set, const std::string& path, const KeyChecker& c) {
      check_section(orientation_section(), set.orientation, path + ".orientation", c);
      if (set.length) check_length(*set.length, path, c);
    };
    return sec;
  }();
  return section;
}

// ---- the entry ----------------------------------------------------------------------------

// `what`: the value's meaning in messages.
Key<DfnSpec> baecher_stop(std::string name, BaecherParams::Stop stop, std::string doc,
                          std::string what) {
  using S = DfnSpec;
  using Stop = BaecherParams::Stop;
  Key<S> k;
  k.name = name;
  k.type = stop == Stop::count ? KeyType::count : KeyType::number;
  k.domain = D::positive();
  if (stop == Stop::count) k.min_integer = 1;
  k.what = std::move(what);
  if (stop == Stop::count) k.min_integer_what = k.what;
  k.doc = std::move(doc);
  k.absent = "one of count, intensity, p20, p21";
  k.applies = kinds({Kind::baecher});
  k.applies_doc = "kind = \"baecher\"";
  k.read = [stop, name](S& s, const ConfigValue& v, KeyReader& r) {
    s.baecher.stop = stop;
    if (stop == Stop::count) {
      s.baecher.count = r.count(v, name);
    } else if (stop == Stop::poisson) {
      s.baecher.intensity = r.number(v, name);
    } else {
      s.baecher.target = r.number(v, name);
    }
  };
  k.get = [stop](const S& s) -> std::optional<ConfigValue> {
    if (s.baecher.stop != stop) return std::nullopt;
    if (stop == Stop::count) return key_detail::count_value(s.baecher.count);
    return ConfigValue::of(stop == Stop::poisson ? s.baecher.intensity : s.baecher.target);
  };
  return k;
}

// The pipeline settings of kind = "image", named as `dfn from-image`'s options.
void add_image_settings(std::vector<Key<DfnSpec>>& keys) {
  using S = DfnSpec;
  auto image = kinds({Kind::image});
  const std::string doc = "kind = \"image\"";
  auto opt_number = [&](std::string name, auto member, std::string text) {
    keys.push_back(with(
        optional_number_key<S>(
            name, [member](auto& s) -> auto& { return s.image.settings.*member; }, D::finite(),
            {.doc = std::move(text), .absent = "the pipeline's default", .absent_comment = "-"}),
        image, doc));
  };
  auto opt_other = [&](std::string name, KeyType type, auto member, std::string text) {
    Key<S> k;
    k.name = name;
    k.type = type;
    k.doc = std::move(text);
    k.absent = "the pipeline's default";
    k.applies = image;
    k.applies_doc = doc;
    k.read = [member, name](S& s, const ConfigValue& v, KeyReader& r) {
      auto& field = s.image.settings.*member;
      using T = typename std::decay_t<decltype(field)>::value_type;
      if constexpr (std::is_same_v<T, bool>) {
        field = r.boolean(v, name);
      } else if constexpr (std::is_same_v<T, std::int64_t>) {
        field = r.integer(v, name);
      } else {
        field = r.string(v, name);
      }
    };
    k.get = [member](const S& s) -> std::optional<ConfigValue> {
      const auto& field = s.image.settings.*member;
      if (!field) return std::nullopt;
      using T = typename std::decay_t<decltype(field)>::value_type;
      if constexpr (std::is_same_v<T, std::int64_t>) {
        return ConfigValue::of(*field);
      } else {
        return ConfigValue::of(*field);
      }
    };
    keys.push_back(std::move(k));
  };
  using IS = ImageSettings;
  opt_other("preset", KeyType::string, &IS::preset,
            "the kind of image: outcrop-photo, drone-orthomosaic, thin-section, binary-map (its "
            "sizes scaled with the image; the other settings override it)");
  opt_other("grey", KeyType::string, &IS::grey,
            "luminance, mean, red, green, blue, min-channel, max-channel");
  opt_other("stretch", KeyType::boolean, &IS::stretch, "stretch the grey levels to 0..255");
  opt_number("smooth", &IS::smooth, "Gaussian sigma, px");
  opt_other("background_median", KeyType::integer, &IS::background_median,
            "odd kernel in [3, 4095], px; 0: off");
  {
    Key<S> k;
    k.name = "threshold";
    k.type = KeyType::string;
    k.doc = "`\"otsu\"`, `\"adaptive\"` or a grey level 0..255";
    k.absent = "the pipeline's default";
    k.applies = image;
    k.applies_doc = doc;
    k.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      if (v.type == ConfigValue::Type::string)
        s.image.settings.threshold = v.string;
      else if (v.is_number())
        s.image.settings.threshold = fmt::format("{}", r.number(v, "threshold"));
      else
        r.fail(v, "threshold", "expected \"otsu\", \"adaptive\" or a grey level 0..255");
    };
    k.get = [](const S& s) -> std::optional<ConfigValue> {
      const auto& t = s.image.settings.threshold;
      if (!t) return std::nullopt;
      if (*t == "otsu" || *t == "adaptive") return ConfigValue::of(*t);
      char* end = nullptr;
      const double level = std::strtod(t->c_str(), &end);
      if (end != nullptr && *end == '\0' && !t->empty() && fmt::format("{}", level) == *t)
        return ConfigValue::of(level);
      return ConfigValue::of(*t);
    };
    keys.push_back(std::move(k));
  }
  opt_other("fractures", KeyType::string, &IS::fractures, "`\"dark\"` or `\"bright\"`");
  opt_other("adaptive_block", KeyType::integer, &IS::adaptive_block,
            "px, odd in [3, 4095] (checked with any threshold)");
  opt_number("adaptive_offset", &IS::adaptive_offset, "grey levels");
  opt_number("ridge", &IS::ridge, "line filter scale, px; 0: off");
  opt_other("close", KeyType::integer, &IS::close, "px");
  opt_other("fill_holes", KeyType::integer, &IS::fill_holes, "px");
  opt_other("max_width", KeyType::integer, &IS::max_width, "px");
  opt_other("min_component", KeyType::integer, &IS::min_component, "px");
  opt_other("thinning", KeyType::string, &IS::thinning, "`\"zhang-suen\"` or `\"guo-hall\"`");
  opt_number("spur", &IS::spur, "px");
  opt_number("junction_merge", &IS::junction_merge, "px");
  opt_number("bridge", &IS::bridge, "px");
  opt_other("join", KeyType::boolean, &IS::join, "join traces through junctions");
  opt_number("join_angle", &IS::join_angle, "degrees");
  opt_number("tolerance", &IS::tolerance, "Douglas-Peucker tolerance, px");
  opt_number("min_length", &IS::min_length, "px");
  {
    Key<S> crop;
    crop.name = "crop";
    crop.type = KeyType::numbers;
    crop.doc = "[x0, y0, x1, y1], px (y down); not with `disc`";
    crop.absent = "the whole image";
    crop.applies = image;
    crop.applies_doc = doc;
    crop.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      const auto c = r.numbers(v, "crop", 4, "[x0, y0, x1, y1] (px, y down)");
      s.image.settings.crop = std::array<double, 4>{c[0], c[1], c[2], c[3]};
    };
    crop.get = [](const S& s) -> std::optional<ConfigValue> {
      if (!s.image.settings.crop) return std::nullopt;
      std::vector<ConfigValue> items;
      for (double x : *s.image.settings.crop) items.push_back(ConfigValue::of(x));
      return ConfigValue::array(std::move(items));
    };
    keys.push_back(crop);
    Key<S> disc = crop;
    disc.name = "disc";
    disc.doc = "[cx, cy, r], px (y down); not with `crop`";
    disc.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      const auto d = r.numbers(v, "disc", 3, "[cx, cy, r] (px, y down)");
      s.image.settings.disc = std::array<double, 3>{d[0], d[1], d[2]};
    };
    disc.get = [](const S& s) -> std::optional<ConfigValue> {
      if (!s.image.settings.disc) return std::nullopt;
      std::vector<ConfigValue> items;
      for (double x : *s.image.settings.disc) items.push_back(ConfigValue::of(x));
      return ConfigValue::array(std::move(items));
    };
    keys.push_back(disc);
  }
  keys.push_back(with(
      optional_number_key<S>(
          "pixel_size", [](auto& s) -> auto& { return s.image.settings.pixel_size; }, D::positive(),
          {.unit = "m",
           .doc = "m per pixel; not with `width` or `fit = true`",
           .absent = "`fit`",
           .absent_comment = "-"}),
      image, doc));
  keys.push_back(
      with(optional_number_key<S>("width", [](auto& s) -> auto& { return s.image.settings.width; },
                                  D::positive(),
                                  {.unit = "m",
                                   .doc = "physical width of the whole image",
                                   .absent = "`fit`",
                                   .absent_comment = "-"}),
           image, doc));
  keys.push_back(with(
      optional_point_key<S>(
          "offset", [](auto& s) -> auto& { return s.image.settings.offset; },
          {.unit = "m", .doc = "added after placement", .absent = "none", .absent_comment = "-"}),
      image, doc));
}

Section<DfnSpec> dfn_section() {
  using S = DfnSpec;
  Section<S> sec{"dfn", true};
  sec.title = "— fractures inserted into the sample";
  sec.doc =
      "Fractures are generated in the sample's domain ([0, W] × [0, H] or the disc) and "
      "inserted after the bonds are made: every bond or touching pair whose link crosses a "
      "fracture is removed and becomes a joint pair (`docs/dfn.md`). The keys of an entry "
      "depend on its `kind`; the Rule column names the kinds a key applies to. Paths of `file` "
      "and `image` entries are relative to the configuration file; the resolved config writes "
      "them absolute. An `image` entry runs the image pipeline on a photograph or fracture map "
      "and fits it to the sample (`docs/imaging.md`, \"In a run configuration\"). In the "
      "Default column, L is the crack length and D the domain's size (the smaller side of a "
      "rectangle, or the diameter of a disc).";
  std::vector<Key<S>>& k = sec.keys;
  k.push_back(required(choice_key<S>("kind", &S::kind,
                                     std::vector{Kind::single, Kind::double_cracks, Kind::baecher,
                                                 Kind::file, Kind::list, Kind::image},
                                     [](Kind v) { return std::string(to_string(v)); }, {}),
                       "single, double, baecher, file, list or image"));
  k.push_back(
      int32_key<S>("set", &S::set, {.doc = "set id of its fractures (file: those without one)"}));
  k.push_back(optional_number_key<S>("aperture", &S::aperture, D::non_negative(),
                                     {.unit = "m",
                                      .doc = "given to every fracture of the entry",
                                      .absent = "none",
                                      .absent_comment = "-"}));
  k.push_back(string_key<S>("name", &S::name, {.doc = "given to every fracture of the entry"}));
  // single and double
  auto single = kinds({Kind::single});
  auto cracks = kinds({Kind::single, Kind::double_cracks});
  k.push_back(
      with(required(choice_key<S>(
                        "arrangement", [](auto& s) -> auto& { return s.double_cracks.arrangement; },
                        std::vector{DoubleArrangement::distant, DoubleArrangement::collinear,
                                    DoubleArrangement::stacked},
                        [](DoubleArrangement a) { return std::string(to_string(a)); }, {}),
                    "distant, collinear or stacked"),
           kinds({Kind::double_cracks}), "kind = \"double\""));
  Key<S> length;
  length.name = "length";
  length.type = KeyType::number;
  length.unit = "m";
  length.domain = D::positive();
  length.doc = "single, double: each crack; baecher: a number (constant) or a table (below)";
  length.required = true;
  length.required_what = "crack length (baecher: a number, or a table {distribution = ...})";
  length.applies = kinds({Kind::single, Kind::double_cracks, Kind::baecher});
  length.applies_doc = "kind = \"single\", \"double\" or \"baecher\"";
  length.read = [](S& s, const ConfigValue& v, KeyReader& r) {
    if (s.kind == Kind::baecher) {
      s.baecher.length = read_length(v, r, "length");
      return;
    }
    if (v.is_table())
      r.fail(v, "length",
             "a length distribution applies to kind = \"baecher\" only; single and double "
             "cracks have one length (a number)");
    (s.kind == Kind::single ? s.single.length : s.double_cracks.length) = r.number(v, "length");
  };
  length.get = [](const S& s) -> std::optional<ConfigValue> {
    if (s.kind == Kind::baecher) return length_value(s.baecher.length);
    return ConfigValue::of(s.kind == Kind::single ? s.single.length : s.double_cracks.length);
  };
  k.push_back(length);
  Key<S> dip;
  dip.name = "dip";
  dip.type = KeyType::number;
  dip.unit = "degrees";
  dip.doc = "from the horizontal, counter-clockwise positive";
  dip.applies = cracks;
  dip.applies_doc = "kind = \"single\" or \"double\"";
  dip.read = [](S& s, const ConfigValue& v, KeyReader& r) {
    (s.kind == Kind::single ? s.single.dip_deg : s.double_cracks.dip_deg) = r.number(v, "dip");
  };
  dip.get = [](const S& s) -> std::optional<ConfigValue> {
    return ConfigValue::of(s.kind == Kind::single ? s.single.dip_deg : s.double_cracks.dip_deg);
  };
  k.push_back(dip);
  Key<S> centre;
  centre.name = "centre";
  centre.type = KeyType::point;
  centre.unit = "m";
  centre.absent = "the middle of the domain";
  centre.applies = cracks;
  centre.applies_doc = "kind = \"single\" or \"double\"";
  centre.read = [](S& s, const ConfigValue& v, KeyReader& r) {
    (s.kind == Kind::single ? s.single.centre : s.double_cracks.centre) = r.point(v, "centre");
  };
  centre.get = [](const S& s) -> std::optional<ConfigValue> {
    const std::optional<Vec2>& c =
        s.kind == Kind::single ? s.single.centre : s.double_cracks.centre;
    if (!c) return std::nullopt;
    return key_detail::point_value(*c);
  };
  k.push_back(centre);
  auto dc = [](auto member) {
    return [member](auto& s) -> auto& {
      return s.double_cracks.*member;
    };
  };
  k.push_back(with(optional_number_key<S>("gap", dc(&DoubleCrackParams::gap), D::non_negative(),
                                          {.unit = "m",
                                           .doc = "tip gap",
                                           .absent = fmt::format("{} L", kDefaultCollinearGap),
                                           .absent_comment = "-"}),
                   arrangement(DoubleArrangement::collinear), "arrangement = \"collinear\""));
  k.push_back(with(optional_number_key<S>("spacing", dc(&DoubleCrackParams::spacing), D::positive(),
                                          {.unit = "m",
                                           .doc = "normal spacing",
                                           .absent = fmt::format("{} L", kDefaultStackedSpacing),
                                           .absent_comment = "-"}),
                   arrangement(DoubleArrangement::stacked), "arrangement = \"stacked\""));
  k.push_back(with(optional_number_key<S>("offset", dc(&DoubleCrackParams::offset), D::finite(),
                                          {.unit = "m",
                                           .doc = "shift along the crack; |offset| < length",
                                           .absent = fmt::format("{}", kDefaultStackedOffset),
                                           .absent_comment = "-"}),
                   arrangement(DoubleArrangement::stacked), "arrangement = \"stacked\""));
  k.push_back(
      with(optional_number_key<S>("normal_separation", dc(&DoubleCrackParams::normal_separation),
                                  D::non_negative(),
                                  {.unit = "m",
                                   .absent = fmt::format("{} D", kDefaultDistantNormal),
                                   .absent_comment = "-"}),
           arrangement(DoubleArrangement::distant), "arrangement = \"distant\""));
  k.push_back(
      with(optional_number_key<S>("along_separation", dc(&DoubleCrackParams::along_separation),
                                  D::non_negative(),
                                  {.unit = "m",
                                   .absent = fmt::format("{} D", kDefaultDistantAlong),
                                   .absent_comment = "-"}),
           arrangement(DoubleArrangement::distant), "arrangement = \"distant\""));
  // baecher
  auto baecher = kinds({Kind::baecher});
  const std::string bdoc = "kind = \"baecher\"";
  k.push_back(baecher_stop("count", BaecherParams::Stop::count, "fractures drawn", "fractures"));
  k.push_back(baecher_stop("intensity", BaecherParams::Stop::poisson,
                           "Poisson centres per unit area, 1/m^2", "fracture centres per m^2"));
  k.push_back(baecher_stop("p20", BaecherParams::Stop::p20, "target fractures per area, 1/m^2",
                           "fractures per m^2"));
  k.push_back(baecher_stop("p21", BaecherParams::Stop::p21, "target length per area, 1/m",
                           "m of fracture per m^2"));
  k.push_back(with(count_key<S>("seed", [](auto& s) -> auto& { return s.baecher.seed; }, {}),
                   baecher, bdoc));
  {
    Key<S> orientation;
    orientation.name = "orientation";
    orientation.type = KeyType::table;
    orientation.doc =
        "{distribution = \"constant\" (dip), \"uniform\" (min, max) or \"von_mises\" (mean, "
        "kappa)}; not with `sets`";
    const OrientationDistribution range{};  // the default: uniform over this range
    orientation.absent =
        fmt::format("{} in [{}, {})", to_string(range.kind), range.min_deg, range.max_deg);
    orientation.applies = baecher;
    orientation.applies_doc = bdoc;
    orientation.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      OrientationSet set;
      set.orientation = read_orientation(v, r, "orientation");
      s.baecher.sets = {set};
    };
    // Written as one of `sets`, which reads back to the same set.
    orientation.get = [](const S&) -> std::optional<ConfigValue> { return std::nullopt; };
    k.push_back(orientation);
    Key<S> sets;
    sets.name = "sets";
    sets.type = KeyType::tables;
    sets.doc = "[[dfn.sets]] {weight, id, orientation, length}; not with `orientation`";
    sets.absent = "one set";
    sets.applies = baecher;
    sets.applies_doc = bdoc;
    sets.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      if (!v.is_array() || v.items.empty() || !v.is_array_of_tables())
        r.fail(v, "sets", "expected one or more [[dfn.sets]] tables");
      s.baecher.sets.clear();
      for (std::size_t i = 0; i < v.items.size(); ++i) {
        OrientationSet set;
        read_section(set_section(), r.nested(&v.items[i], fmt::format("{}[{}]", r.full("sets"), i)),
                     set);
        s.baecher.sets.push_back(std::move(set));
      }
    };
    sets.get = [](const S& s) -> std::optional<ConfigValue> {
      if (s.baecher.sets.empty()) return std::nullopt;
      std::vector<ConfigValue> items;
      for (const OrientationSet& set : s.baecher.sets) {
        ConfigValue t = ConfigValue::table();
        for (const Key<OrientationSet>& key : set_section().keys)
          if (auto v = key.get(set)) t.set(key.name, *v);
        items.push_back(std::move(t));
      }
      return ConfigValue::array(std::move(items));
    };
    k.push_back(sets);
  }
  k.push_back(with(bool_key<S>("truncate", [](auto& s) -> auto& { return s.baecher.truncate; },
                               {.doc = "clip the fractures at the domain"}),
                   baecher, bdoc));
  k.push_back(with(
      number_key<S>("margin", [](auto& s) -> auto& { return s.baecher.margin; }, D::non_negative(),
                    {.unit = "m", .doc = "the generation region is the domain grown by it"}),
      baecher, bdoc));
  k.push_back(with(count_key<S>(
                       "max_fractures", [](auto& s) -> auto& { return s.baecher.max_fractures; },
                       {.doc = "guard for the target rules"}, 1, "fractures"),
                   baecher, bdoc));
  // file and image
  auto files = kinds({Kind::file, Kind::image});
  {
    Key<S> path;
    path.name = "path";
    path.type = KeyType::string;
    path.doc = "file: the fracture file; image: PNG, TIFF or JPEG";
    path.required = true;
    path.required_what = "the fracture file, or the image";
    path.applies = files;
    path.applies_doc = "kind = \"file\" or \"image\"";
    path.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      const std::string p = r.string(v, "path");
      if (p.empty()) r.fail(v, "path", "expected a file name, got an empty string");
      (s.kind == Kind::file ? s.file.path : s.image.path) = config_path(p, r.source());
    };
    path.get = [](const S& s) -> std::optional<ConfigValue> {
      return ConfigValue::of(s.kind == Kind::file ? s.file.path : s.image.path);
    };
    k.push_back(path);
  }
  auto file = kinds({Kind::file});
  const std::string fdoc = "kind = \"file\"";
  {
    Key<S> format;
    format.name = "format";
    format.type = KeyType::choice;
    format.choices = {"csv", "fracpaq", "geojson", "json"};
    format.doc = "the file's format";
    format.absent = "from the extension";
    format.applies = file;
    format.applies_doc = fdoc;
    format.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      static const std::vector<FractureFormat> values = {
          FractureFormat::csv, FractureFormat::fracpaq, FractureFormat::geojson,
          FractureFormat::json};
      static const std::vector<std::string> names = {"csv", "fracpaq", "geojson", "json"};
      if (v.type == ConfigValue::Type::string && v.string == "vtp")
        r.fail(v, "format", "vtp files cannot be read");
      s.file.format = values[r.choice(v, "format", names)];
    };
    format.get = [](const S& s) -> std::optional<ConfigValue> {
      if (!s.file.format) return std::nullopt;
      return ConfigValue::of(std::string(to_string(*s.file.format)));
    };
    k.push_back(format);
  }
  k.push_back(
      with(optional_number_key<S>("scale", [](auto& s) -> auto& { return s.file.transform.scale; },
                                  D::positive(),
                                  {.doc = "model units per file unit; not with `fit`",
                                   .absent = "1",
                                   .absent_comment = "-"}),
           file, fdoc));
  {
    Key<S> fit;
    fit.name = "fit";
    fit.type = KeyType::numbers;
    fit.unit = "m";
    fit.domain = D::positive();
    fit.doc =
        "file: [W, H], scale the traces' extent into W × H; image: `true` (scale the image to "
        "the sample) or `false` (with `pixel_size` or `width`)";
    fit.absent = "file: no fit; image: true unless scaled";
    fit.applies = files;
    fit.applies_doc = "kind = \"file\" or \"image\"";
    fit.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      if (s.kind == Kind::image) {
        s.image.fit = r.boolean(v, "fit");
        return;
      }
      const auto f = r.numbers(v, "fit", 2, "[W, H]");
      if (!(f[0] > 0.0) || !(f[1] > 0.0)) r.fail(v, "fit", "W and H must be > 0");
      s.file.transform.fit = std::array<double, 2>{f[0], f[1]};
    };
    fit.get = [](const S& s) -> std::optional<ConfigValue> {
      if (s.kind == Kind::image) return ConfigValue::of(s.image.fit);
      if (!s.file.transform.fit) return std::nullopt;
      return ConfigValue::array({ConfigValue::of((*s.file.transform.fit)[0]),
                                 ConfigValue::of((*s.file.transform.fit)[1])});
    };
    k.push_back(fit);
  }
  {
    Key<S> offset = point_key<S>("offset", [](auto& s) -> auto& { return s.file.transform.offset; },
                                 {.unit = "m", .doc = "added after scaling"});
    k.push_back(with(offset, file, fdoc));
  }
  {
    // "auto" | "yes" | "no", or true / false as before.
    Key<S> flip;
    flip.name = "flip_y";
    flip.type = KeyType::string;
    flip.doc =
        "`\"auto\"` (mirror files whose y points down: image coordinates, FracPaQ), `\"yes\"`, "
        "`\"no\"`, or `true` / `false`";
    flip.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      if (v.type == ConfigValue::Type::boolean) {
        s.file.flip = v.boolean ? FlipY::yes : FlipY::no;
        return;
      }
      if (v.type != ConfigValue::Type::string)
        r.fail(v, "flip_y",
               fmt::format("expected \"auto\", \"yes\", \"no\" (or true / false), got {}",
                           describe(v)));
      try {
        s.file.flip = parse_flip_y(v.string);
      } catch (const Error& e) {
        r.fail(v, "flip_y", e.what());
      }
    };
    flip.get = [](const S& s) -> std::optional<ConfigValue> {
      return ConfigValue::of(std::string(to_string(s.file.flip)));
    };
    k.push_back(with(flip, file, fdoc));
  }
  k.push_back(with(bool_key<S>("skip_invalid", [](auto& s) -> auto& { return s.file.skip_invalid; },
                               {.doc = "skip malformed rows instead of failing"}),
                   file, fdoc));
  // list
  {
    Key<S> segments;
    segments.name = "segments";
    segments.type = KeyType::numbers;
    segments.unit = "m";
    segments.doc = "[[x1, y1, x2, y2], ...]";
    segments.required = true;
    segments.required_what = "[[x1, y1, x2, y2], ...]";
    segments.applies = kinds({Kind::list});
    segments.applies_doc = "kind = \"list\"";
    segments.read = [](S& s, const ConfigValue& v, KeyReader& r) {
      if (!v.is_array() || v.items.empty())
        r.fail(v, "segments", "expected [[x1, y1, x2, y2], ...]");
      s.segments.clear();
      for (const ConfigValue& e : v.items) {
        if (!e.is_array() || e.items.size() != 4)
          r.fail(e, "segments", "each segment is [x1, y1, x2, y2]");
        const auto p = r.numbers(e, "segments");
        if (p[0] == p[2] && p[1] == p[3]) r.fail(e, "segments", "segment has zero length");
        s.segments.push_back({p[0], p[1], p[2], p[3]});
      }
    };
    segments.get = [](const S& s) -> std::optional<ConfigValue> {
      std::vector<ConfigValue> items;
      for (const auto& seg : s.segments) {
        std::vector<ConfigValue> p;
        for (double x : seg) p.push_back(ConfigValue::of(x));
        items.push_back(ConfigValue::array(std::move(p)));
      }
      return ConfigValue::array(std::move(items));
    };
    k.push_back(segments);
  }
  add_image_settings(k);
  k.push_back(with(bool_key<S>("pictures", [](auto& s) -> auto& { return s.image.pictures; },
                               {.doc = "write the pipeline's stage pictures into the run folder"}),
                   kinds({Kind::image}), "kind = \"image\""));
  k.push_back(with(bool_key<S>("clip", &S::clip, {.doc = "truncate the fractures at the domain"}),
                   kinds({Kind::single, Kind::double_cracks, Kind::file, Kind::list, Kind::image}),
                   "every kind but \"baecher\" (which has `truncate`)"));

  sec.unknown_hint = [](std::string_view key, const S& spec) -> std::string {
    if (spec.kind == Kind::baecher && key == "clip")
      return fmt::format("baecher fractures are truncated by 'truncate' (default {})",
                         BaecherParams{}.truncate);
    if (spec.kind != Kind::image) return {};
    std::string underscored(key);
    std::replace(underscored.begin(), underscored.end(), '-', '_');
    if (underscored != key)
      return fmt::format("unknown key; TOML keys use '_' where the command line uses '-': write {}",
                         underscored);
    if (key == "no_join") return "unknown key; write join = false";
    return {};
  };
  // A baecher entry's length table and sets (its `orientation` is read as one of the sets; a
  // constant length, a number, is the `length` key's).
  sec.check_nested = [](const S& spec, const std::string& path, const KeyChecker& c) {
    if (spec.kind != Kind::baecher) return;
    if (spec.baecher.length.kind != LK::constant) check_length(spec.baecher.length, path, c);
    for (std::size_t i = 0; i < spec.baecher.sets.size(); ++i)
      check_section(set_section(), spec.baecher.sets[i], fmt::format("{}.sets[{}]", path, i), c);
  };
  sec.finish = [](S& spec, const std::vector<std::string>& given, KeyReader& r) {
    spec.source = r.source();
    spec.line = r.table() != nullptr ? r.table()->at.line : 0;
    spec.column = r.table() != nullptr ? r.table()->at.column : 0;
    spec.key = r.path();
    if (spec.kind == Kind::baecher) {
      int stops = 0;
      for (const char* stop : {"count", "intensity", "p20", "p21"}) stops += has(given, stop);
      if (stops != 1)
        r.fail_table(
            "", fmt::format("give exactly one of count, intensity, p20, p21 (found {})", stops));
      if (has(given, "orientation") && has(given, "sets"))
        r.fail_key("sets", "give either an orientation table or [[dfn.sets]], not both");
    }
    if (spec.kind == Kind::file && has(given, "scale") && has(given, "fit"))
      r.fail_key("fit", "give either scale or fit, not both");
    if (spec.kind == Kind::image) {
      const ImageSettings& st = spec.image.settings;
      if (st.crop && st.disc) r.fail_key("disc", "give either crop or disc, not both");
      if (st.pixel_size && st.width)
        r.fail_key("width", "give either pixel_size or width, not both");
      const bool scaled = st.pixel_size || st.width;
      if (has(given, "fit") && spec.image.fit && scaled)
        r.fail_key("fit", fmt::format("fit = true scales the image to the sample; {} gives the "
                                      "scale instead: give one of them",
                                      st.pixel_size ? "pixel_size" : "width"));
      if (has(given, "fit") && !spec.image.fit && !scaled)
        r.fail_key("fit",
                   "fit = false needs the scale: give pixel_size (m per pixel) or width (m)");
      spec.image.fit = !scaled;
    }
  };
  return sec;
}

}  // namespace

const Section<DfnSpec>& dfn_entry_section() {
  static const Section<DfnSpec> section = dfn_section();
  return section;
}

std::vector<SectionInfo> dfn_nested_schema() {
  std::vector<SectionInfo> infos = {describe_section(length_section()),
                                    describe_section(orientation_section()),
                                    describe_section(set_section())};
  for (SectionInfo& info : infos) info.path = "dfn." + info.path;
  infos[0].title = "— the length distribution of a baecher entry (or a number: constant)";
  infos[1].title = "— the orientation distribution of a baecher entry";
  infos[2].title = "— orientation sets of a baecher entry";
  return infos;
}

DfnSpec read_dfn_entry(const KeyReader& reader) {
  DfnSpec spec;
  read_section(dfn_entry_section(), reader, spec);
  return spec;
}

}  // namespace demdfn
