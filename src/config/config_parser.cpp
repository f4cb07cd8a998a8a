// TOML run configuration -> typed Config, in two passes.
//
// The parser checks structure: known tables and keys, types, enum spellings, array lengths,
// and records where each key was written. The validator then checks every value rule and
// cross-field rule on the typed Config, naming the position the parser recorded. Because
// validate_config runs the same validator (without positions), a Config built in code obeys
// exactly the rules of one read from a file, and each rule is written once.
//
// Adding a section: write one parse_<section>(Reader, Struct&) that reads its keys and ends
// with reader.reject_unknown(), call it from parse_config, add its value rules to
// validate(), its keys to config_writer.cpp and docs/config.md.
#include "config/config_parser.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "config/config_writer.hpp"
#include "core/error.hpp"
#include "dfn/dfn_spec_toml.hpp"
#include "dfn/toml_table_reader.hpp"
#include "imaging/image_settings.hpp"
#include "measure/contact_counting.hpp"

namespace demdfn {
namespace {

// ---------------------------------------------------------------------------------------
// Positions and messages

struct Position {
  std::uint32_t line = 0;  // 0: unknown
  std::uint32_t column = 0;
};

// Full key ("material.bond.cohesion", "wall[1].p2", or a table: "wall[1]") -> where its
// value (or header) was written.
using Locations = std::map<std::string, Position, std::less<>>;

Position position_of(const toml::source_region& region) {
  return {region.begin.line, region.begin.column};
}

[[noreturn]] void fail(const std::string& source, Position at, std::string_view key,
                       std::string_view rule) {
  std::string where = source;
  if (at.line != 0) where += fmt::format(":{}:{}", at.line, at.column);
  if (key.empty()) throw Error(fmt::format("{}: {}", where, rule));
  throw Error(fmt::format("{}: {}: {}", where, key, rule));
}

// A number as TOML would write it, so that a float is told apart from an integer.
std::string float_text(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEni") == std::string::npos) s += ".0";
  return s;
}

std::string describe(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return fmt::format("\"{}\"", node.as_string()->get());
    case toml::node_type::integer:
      return fmt::format("{}", node.as_integer()->get());
    case toml::node_type::floating_point:
      return float_text(node.as_floating_point()->get());
    case toml::node_type::boolean:
      return node.as_boolean()->get() ? "true" : "false";
    case toml::node_type::array:
      return fmt::format("an array of {} element(s)", node.as_array()->size());
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The closest valid key, when it is close enough to be a likely typo.
std::optional<std::string> closest(std::string_view key, const std::vector<std::string>& valid) {
  std::optional<std::string> best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& candidate : valid) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  if (best && (best_distance <= 2 || 3 * best_distance <= key.size())) return best;
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------
// Reader: one TOML table (possibly absent) at a key path. Every key asked for is recorded
// as known, so reject_unknown() can list the valid keys without a second list to keep in
// sync, and every key found has its position recorded for the validator.

struct Context {
  std::string source;
  Locations locations;
};

class Reader {
 public:
  Reader(Context& context, const toml::table* table, std::string path)
      : context_(&context), table_(table), path_(std::move(path)) {
    if (table_ != nullptr && !path_.empty()) {
      context_->locations.emplace(path_, position_of(table_->source()));
    }
  }

  std::string full(std::string_view key) const {
    return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
  }
  bool has(std::string_view key) const { return table_ != nullptr && table_->contains(key); }

  // A number: a TOML float or integer, finite.
  void read(std::string_view key, double& out) {
    if (const toml::node* node = find(key)) out = number(*node, full(key));
  }
  void read(std::string_view key, std::optional<double>& out) {
    if (const toml::node* node = find(key)) out = number(*node, full(key));
  }
  void read(std::string_view key, std::uint64_t& out) {
    if (const toml::node* node = find(key)) {
      const std::int64_t v = integer(*node, key);
      if (v < 0) fail_at(*node, key, fmt::format("expected an integer >= 0, got {}", v));
      out = static_cast<std::uint64_t>(v);
    }
  }
  void read(std::string_view key, int& out) {
    if (const toml::node* node = find(key)) {
      const std::int64_t v = integer(*node, key);
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
        fail_at(*node, key, fmt::format("expected a 32-bit integer, got {}", v));
      }
      out = static_cast<int>(v);
    }
  }
  void read(std::string_view key, bool& out) {
    if (const toml::node* node = find(key)) {
      if (!node->is_boolean()) {
        fail_at(*node, key, fmt::format("expected true or false, got {}", describe(*node)));
      }
      out = node->as_boolean()->get();
    }
  }
  void read(std::string_view key, std::string& out) {
    if (const toml::node* node = find(key)) {
      if (!node->is_string()) {
        fail_at(*node, key, fmt::format("expected a string, got {}", describe(*node)));
      }
      out = node->as_string()->get();
    }
  }
  // A point or vector: an array of two numbers [x, y].
  void read(std::string_view key, Vec2& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const toml::array* array = node->as_array();
    if (array == nullptr || array->size() != 2) {
      fail_at(*node, key,
              fmt::format("expected an array of 2 numbers [x, y], got {}", describe(*node)));
    }
    out.x = number((*array)[0], full(key));
    out.y = number((*array)[1], full(key));
  }
  // An array of numbers.
  void read(std::string_view key, std::vector<double>& out) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const toml::array* array = node->as_array();
    if (array == nullptr)
      fail_at(*node, key, fmt::format("expected an array of numbers, got {}", describe(*node)));
    out.clear();
    for (std::size_t k = 0; k < array->size(); ++k) out.push_back(number((*array)[k], full(key)));
  }
  // One of a list of names (config_writer's name_of spells them).
  template <class Enum>
  void read(std::string_view key, Enum& out, std::initializer_list<Enum> options) {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    std::string valid;
    for (Enum option : options) {
      if (node->is_string() && node->as_string()->get() == name_of(option)) {
        out = option;
        return;
      }
      valid += fmt::format("{}\"{}\"", valid.empty() ? "" : ", ", name_of(option));
    }
    fail_at(*node, key, fmt::format("expected one of {}, got {}", valid, describe(*node)));
  }

  // A sub-table; an absent one gives a Reader that reads nothing (all defaults).
  Reader table(std::string_view key) {
    const toml::node* node = find(key);
    if (node != nullptr && !node->is_table()) {
      fail_at(*node, key, fmt::format("expected a table [{}], got {}", full(key), describe(*node)));
    }
    return Reader(*context_, node != nullptr ? node->as_table() : nullptr, full(key));
  }

  // [[key]] blocks, in file order; absent: none.
  // The raw tables of an array of tables, for sections parsed elsewhere (they check their
  // own keys).
  std::vector<const toml::table*> raw_tables(std::string_view key) {
    std::vector<const toml::table*> out;
    for (Reader& r : tables(key)) out.push_back(r.table_);
    return out;
  }

  std::vector<Reader> tables(std::string_view key) {
    std::vector<Reader> readers;
    const toml::node* node = find(key);
    if (node == nullptr) return readers;
    const toml::array* array = node->as_array();
    if (array == nullptr || !(array->empty() || array->is_array_of_tables())) {
      fail_at(*node, key,
              fmt::format("expected an array of tables (one [[{}]] block each), got {}", full(key),
                          node->is_table() ? "a single table" : describe(*node)));
    }
    for (std::size_t i = 0; i < array->size(); ++i) {
      readers.emplace_back(*context_, (*array)[i].as_table(), fmt::format("{}[{}]", full(key), i));
    }
    return readers;
  }

  [[noreturn]] void missing(std::string_view key, std::string_view what) const {
    fail(context_->source, table_ != nullptr ? position_of(table_->source()) : Position{},
         full(key), fmt::format("missing required key ({})", what));
  }

  // The one unknown-key check: every key of this table must have been asked for.
  void reject_unknown() const {
    if (table_ == nullptr) return;
    for (auto&& [key, node] : *table_) {
      const std::string_view name = key.str();
      if (std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
      const bool is_table = node.is_table() || node.is_array_of_tables();
      std::string rule = is_table ? "unknown table" : "unknown key";
      if (auto suggestion = closest(name, known_)) {
        rule += fmt::format(" (did you mean '{}'?)", *suggestion);
      }
      std::string valid;
      for (const std::string& k : known_)
        valid += fmt::format("{}{}", valid.empty() ? "" : ", ", k);
      rule += path_.empty() ? fmt::format("; valid top-level tables: {}", valid)
                            : fmt::format("; valid keys in [{}]: {}", path_, valid);
      Position at = position_of(key.source());
      if (at.line == 0) at = position_of(node.source());
      fail(context_->source, at, full(name), rule);
    }
  }

 private:
  const toml::node* find(std::string_view key) {
    known_.emplace_back(key);
    if (table_ == nullptr) return nullptr;
    const toml::node* node = table_->get(key);
    if (node != nullptr) context_->locations.emplace(full(key), position_of(node->source()));
    return node;
  }

  double number(const toml::node& node, const std::string& full_key) const {
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    if (const auto* f = node.as_floating_point()) {
      if (!std::isfinite(f->get())) {
        fail(context_->source, position_of(node.source()), full_key,
             fmt::format("expected a finite number, got {}", describe(node)));
      }
      return f->get();
    }
    fail(context_->source, position_of(node.source()), full_key,
         fmt::format("expected a number, got {}", describe(node)));
  }

  std::int64_t integer(const toml::node& node, std::string_view key) const {
    if (const auto* i = node.as_integer()) return i->get();
    fail_at(node, key, fmt::format("expected an integer, got {}", describe(node)));
  }

  [[noreturn]] void fail_at(const toml::node& node, std::string_view key,
                            std::string_view rule) const {
    fail(context_->source, position_of(node.source()), full(key), rule);
  }

  Context* context_;
  const toml::table* table_;
  std::string path_;
  std::vector<std::string> known_;
};

// ---------------------------------------------------------------------------------------
// Sections: one function each.

void parse_sample(Reader r, SampleParams& s) {
  r.read("shape", s.shape, {SampleParams::Shape::rectangle, SampleParams::Shape::disc});
  r.read("width", s.width);
  r.read("height", s.height);
  r.read("diameter", s.diameter);
  r.read("thickness", s.thickness);
  r.reject_unknown();
}

void parse_packing(Reader r, PackingParams& p) {
  using Kind = PackingParams::Kind;
  r.read("type", p.kind, {Kind::hexagonal, Kind::square, Kind::polydisperse});
  r.read("radius", p.radius);
  r.read("radius_ratio", p.radius_ratio);
  r.read("seed", p.seed);
  r.read("bond_gap_tolerance", p.bond_gap_tolerance);
  r.reject_unknown();
}

// The two stiffness forms. `s` arrives holding the default (modulus, stiffness_ratio): the
// modulus form keeps whichever default half was not given; the direct form replaces it
// entirely. Mixing forms, or half a direct form, is left for the validator to reject.
void parse_stiffness(Reader& r, StiffnessInput& s) {
  StiffnessInput given = StiffnessInput::none();
  r.read("modulus", given.modulus);
  r.read("stiffness_ratio", given.stiffness_ratio);
  r.read("normal_stiffness", given.normal);
  r.read("shear_stiffness", given.shear);
  if (given.normal || given.shear) {
    s = given;
  } else {
    if (given.modulus) s.modulus = given.modulus;
    if (given.stiffness_ratio) s.stiffness_ratio = given.stiffness_ratio;
  }
}

void parse_contact(Reader r, ContactParams& c) {
  parse_stiffness(r, c.stiffness);
  r.read("friction", c.friction);
  r.reject_unknown();
}

void parse_bond(Reader r, BondParams& b) {
  using Scatter = BondParams::Scatter;
  r.read("enabled", b.enabled);
  parse_stiffness(r, b.stiffness);
  r.read("tensile_strength", b.tensile_strength);
  r.read("cohesion", b.cohesion);
  r.read("friction_angle", b.friction_angle_deg);
  r.read("radius_multiplier", b.radius_multiplier);
  r.read("strength_scatter", b.strength_scatter,
         {Scatter::none, Scatter::weibull, Scatter::normal});
  r.read("weibull_modulus", b.weibull_modulus);
  r.read("coefficient_of_variation", b.coefficient_of_variation);
  r.read("scatter_seed", b.scatter_seed);
  r.reject_unknown();
}

void parse_joint(Reader r, JointParams& j) {
  r.read("model", j.law, {JointParams::Law::frictional, JointParams::Law::smooth});
  r.read("friction", j.friction);
  r.read("normal_stiffness", j.normal_stiffness);
  r.read("shear_stiffness", j.shear_stiffness);
  r.read("dilation_deg", j.dilation_deg);
  r.reject_unknown();
}

void parse_material(Reader r, MaterialParams& m) {
  r.read("density", m.density);
  parse_contact(r.table("contact"), m.contact);
  parse_bond(r.table("bond"), m.bond);
  parse_joint(r.table("joint"), m.joint);
  r.reject_unknown();
}

WallParams parse_wall(Reader r, std::size_t index) {
  WallParams w;
  w.name = fmt::format("wall{}", index);
  r.read("name", w.name);
  if (!r.has("p1")) r.missing("p1", "first end point [x, y], m");
  if (!r.has("p2")) r.missing("p2", "second end point [x, y], m");
  r.read("p1", w.p1);
  r.read("p2", w.p2);
  r.read("velocity", w.velocity);
  r.read("friction", w.friction);
  r.reject_unknown();
  return w;
}

GripParams parse_grip(Reader r, std::size_t index) {
  GripParams g;
  g.name = fmt::format("grip{}", index);
  r.read("name", g.name);
  if (!r.has("y_min")) r.missing("y_min", "lower edge of the band, m");
  if (!r.has("y_max")) r.missing("y_max", "upper edge of the band, m");
  r.read("x_min", g.x_min);
  r.read("x_max", g.x_max);
  r.read("y_min", g.y_min);
  r.read("y_max", g.y_max);
  r.read("velocity", g.velocity);
  r.read("lateral_free", g.lateral_free);
  r.reject_unknown();
  return g;
}

void parse_test(Reader r, TestParams& t) {
  using Kind = TestParams::Kind;
  r.read("type", t.kind, {Kind::none, Kind::tension, Kind::compression, Kind::brazilian});
  r.read("strain_rate", t.strain_rate);
  r.read("platen_velocity", t.platen_velocity);
  r.read("platen_friction", t.platen_friction);
  r.read("grip_thickness", t.grip_thickness);
  r.read("grip_lateral_free", t.grip_lateral_free);
  r.read("equilibration_steps", t.equilibration_steps);
  r.read("ramp_steps", t.ramp_steps);
  r.read("max_strain", t.max_strain);
  r.read("post_peak_fraction", t.post_peak_fraction);
  r.read("record_interval", t.record_interval);
  r.read("fit_from", t.fit_from);
  r.read("fit_to", t.fit_to);
  r.reject_unknown();
}

void parse_measure(Reader r, MeasureParams& m) {
  using Form = MeasureParams::Form;
  r.read("window_ratios", m.window_ratios);
  r.read("map_ratios", m.map_ratios);
  r.read("rule", m.rule);
  r.read("form", m.form, {Form::itasca, Form::thornton});
  r.read("spacing_factor", m.spacing_factor);
  r.read("margin", m.margin);
  r.read("invert", m.invert);
  r.read("extraction", m.extraction,
         {MeasureParams::Extraction::components, MeasureParams::Extraction::skeleton});
  r.read("tolerance", m.tolerance);
  r.reject_unknown();
}

StageParams parse_stage(Reader r, std::size_t index) {
  using Kind = StageParams::Kind;
  StageParams st;
  st.name = fmt::format("stage{}", index);
  r.read("name", st.name);
  if (!r.has("at"))
    r.missing("at", "when to save the state: initial, strain, pre_peak, peak, post_peak or end");
  r.read("at", st.kind,
         {Kind::initial, Kind::strain, Kind::pre_peak, Kind::peak, Kind::post_peak, Kind::end});
  r.read("value", st.value);
  r.reject_unknown();
  return st;
}

void parse_solver(Reader r, SolverParams& s) {
  r.read("steps", s.steps);
  r.read("damping", s.damping);
  r.read("safety", s.safety);
  r.read("time_step", s.time_step);
  r.read("skin", s.skin);
  r.read("threads", s.threads);
  r.read("density_scaling", s.density_scaling);
  r.read("guard_interval", s.guard_interval);
  r.reject_unknown();
}

void parse_output(Reader r, OutputParams& o) {
  r.read("vtk_interval", o.vtk_interval);
  r.read("progress_interval", o.progress_interval);
  r.read("state_files", o.state_files);
  r.read("aperture_interval", o.aperture_interval);
  r.reject_unknown();
}

// ---------------------------------------------------------------------------------------
// Validator

class Checker {
 public:
  Checker(const std::string& source, const Locations* locations)
      : source_(source), locations_(locations) {}

  // Fails with `rule` at the position of `key`, or of the first of `also` that was written,
  // or of the nearest enclosing table that was written.
  void require(bool ok, std::string_view key, const std::function<std::string()>& rule,
               std::initializer_list<std::string_view> also = {}) const {
    if (!ok) fail(source_, locate(key, also), key, rule());
  }

  void finite(double v, std::string_view key, std::string_view unit) const {
    require(std::isfinite(v), key,
            [&] { return fmt::format("expected a finite number ({}), got {}", unit, v); });
  }
  void positive(double v, std::string_view key, std::string_view unit) const {
    require(std::isfinite(v) && v > 0.0, key,
            [&] { return fmt::format("expected a positive number ({}), got {}", unit, v); });
  }
  void non_negative(double v, std::string_view key, std::string_view unit) const {
    require(std::isfinite(v) && v >= 0.0, key,
            [&] { return fmt::format("expected a number >= 0 ({}), got {}", unit, v); });
  }
  // lo <= v < hi (or lo < v when open_low; v <= hi when closed_high).
  void in_range(double v, double lo, double hi, bool open_low, bool closed_high,
                std::string_view key, std::string_view what) const {
    const bool ok =
        std::isfinite(v) && (open_low ? v > lo : v >= lo) && (closed_high ? v <= hi : v < hi);
    require(ok, key, [&] {
      return fmt::format("expected a number in {}{}, {}{} ({}), got {}", open_low ? '(' : '[', lo,
                         hi, closed_high ? ']' : ')', what, v);
    });
  }
  // TOML integers are signed 64-bit: larger values could not be written back.
  void toml_integer(std::uint64_t v, std::string_view key) const {
    constexpr auto max = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    require(v <= max, key, [&] {
      return fmt::format("expected an integer <= {} (TOML integers are 64-bit signed), got {}", max,
                         v);
    });
  }

 private:
  Position locate(std::string_view key, std::initializer_list<std::string_view> also) const {
    if (locations_ == nullptr) return {};
    if (auto it = locations_->find(key); it != locations_->end()) return it->second;
    for (std::string_view k : also) {
      if (auto it = locations_->find(k); it != locations_->end()) return it->second;
    }
    std::string_view parent = key;
    while (!parent.empty()) {
      const std::size_t cut = parent.find_last_of(".[");
      parent = parent.substr(0, cut == std::string_view::npos ? 0 : cut);
      if (auto it = locations_->find(parent); it != locations_->end()) return it->second;
    }
    return {};
  }

  const std::string& source_;
  const Locations* locations_;
};

void check_stiffness(const Checker& c, const StiffnessInput& s, const std::string& table,
                     std::string_view modulus_unit, std::string_view direct_unit) {
  const std::string modulus = table + ".modulus";
  const std::string ratio = table + ".stiffness_ratio";
  const std::string normal = table + ".normal_stiffness";
  const std::string shear = table + ".shear_stiffness";
  const bool modulus_form = s.modulus || s.stiffness_ratio;
  const bool direct_form = s.normal || s.shear;
  const std::string either =
      "give either modulus (and optionally stiffness_ratio) or normal_stiffness and "
      "shear_stiffness, not both forms";
  if (modulus_form && direct_form) {
    const std::string& direct_key = s.normal ? normal : shear;
    const std::string& modulus_key = s.modulus ? modulus : ratio;
    c.require(false, direct_key,
              [&] { return fmt::format("cannot be combined with {}: {}", modulus_key, either); });
  }
  if (direct_form) {
    c.require(s.normal.has_value(), normal,
              [&] {
                return fmt::format(
                    "missing: shear_stiffness is given, so normal_stiffness is needed too ({})",
                    either);
              },
              {shear});
    c.require(s.shear.has_value(), shear,
              [&] {
                return fmt::format(
                    "missing: normal_stiffness is given, so shear_stiffness is needed too ({})",
                    either);
              },
              {normal});
    c.positive(*s.normal, normal, direct_unit);
    c.positive(*s.shear, shear, direct_unit);
    return;
  }
  c.require(s.modulus.has_value(), modulus,
            [&] { return "missing: no stiffness given (" + either + ")"; });
  c.require(s.stiffness_ratio.has_value(), ratio,
            [&] { return "missing: modulus is given without stiffness_ratio"; });
  c.positive(*s.modulus, modulus, modulus_unit);
  c.positive(*s.stiffness_ratio, ratio, "kn/ks");
}

void validate_joint(const Checker& c, const JointParams& j) {
  c.non_negative(j.friction, "material.joint.friction", "Coulomb coefficient");
  const std::string normal = "material.joint.normal_stiffness";
  const std::string shear = "material.joint.shear_stiffness";
  const std::string both =
      "give both normal_stiffness and shear_stiffness, or neither (then each joint contact takes "
      "its pair's contact stiffness)";
  c.require(j.normal_stiffness.has_value() || !j.shear_stiffness.has_value(), normal,
            [&] { return "missing: shear_stiffness is given (" + both + ")"; }, {shear});
  c.require(j.shear_stiffness.has_value() || !j.normal_stiffness.has_value(), shear,
            [&] { return "missing: normal_stiffness is given (" + both + ")"; }, {normal});
  if (j.normal_stiffness) c.positive(*j.normal_stiffness, normal, "N/m");
  if (j.shear_stiffness) c.positive(*j.shear_stiffness, shear, "N/m");
  c.in_range(j.dilation_deg, 0.0, 90.0, false, false, "material.joint.dilation_deg", "degrees");
  c.require(
      j.dilation_deg == 0.0 || j.law == JointParams::Law::smooth, "material.joint.dilation_deg",
      [] {
        return std::string(
            "a dilation angle needs the smooth-joint law: set material.joint.model = \"smooth\"");
      });
}

void check_names(const Checker& c, const std::vector<std::string>& names, std::string_view table) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = fmt::format("{}[{}].name", table, i);
    c.require(!names[i].empty(), key, [] { return std::string("expected a non-empty name"); });
    for (std::size_t j = 0; j < i; ++j) {
      c.require(names[i] != names[j], key, [&] {
        return fmt::format("duplicate name \"{}\" (also {}[{}].name); names must be unique",
                           names[i], table, j);
      });
    }
  }
}

void validate_test(const Checker& c, const Config& config) {
  using Kind = TestParams::Kind;
  const TestParams& t = config.test;
  c.positive(t.strain_rate, "test.strain_rate", "1/s");
  if (t.platen_velocity) c.positive(*t.platen_velocity, "test.platen_velocity", "m/s");
  c.non_negative(t.platen_friction, "test.platen_friction", "Coulomb coefficient");
  c.positive(t.grip_thickness, "test.grip_thickness", "mean particle diameters");
  c.non_negative(t.max_strain, "test.max_strain", "strain");
  c.in_range(t.post_peak_fraction, 0.0, 1.0, false, false, "test.post_peak_fraction",
             "fraction of the peak stress");
  c.require(t.record_interval >= 1, "test.record_interval", [&] {
    return fmt::format("expected an integer >= 1 (steps), got {}", t.record_interval);
  });
  c.in_range(t.fit_from, 0.0, 1.0, false, false, "test.fit_from", "fraction of the peak stress");
  c.in_range(t.fit_to, 0.0, 1.0, true, true, "test.fit_to", "fraction of the peak stress");
  c.require(t.fit_from < t.fit_to, "test.fit_from", [&] {
    return fmt::format("expected fit_from < fit_to = {}, got {}", t.fit_to, t.fit_from);
  });
  c.toml_integer(t.equilibration_steps, "test.equilibration_steps");
  c.toml_integer(t.ramp_steps, "test.ramp_steps");
  c.toml_integer(t.record_interval, "test.record_interval");
  const bool disc = config.sample.shape == SampleParams::Shape::disc;
  if (t.kind == Kind::brazilian)
    c.require(disc, "test.type", [] {
      return std::string("a Brazilian test needs a disc sample: set sample.shape = \"disc\"");
    });
  if (t.kind == Kind::tension || t.kind == Kind::compression)
    c.require(!disc, "test.type", [] {
      return std::string(
          "tension and compression tests need a rectangular sample (sample.shape = \"rectangle\")");
    });
  if (t.kind != Kind::none)
    c.require(config.walls.empty() && config.grips.empty(), "test.type", [] {
      return std::string(
          "a test adds its own platens or grips: remove the [[wall]] and [[grip]] tables");
    });
  std::vector<std::string> names;
  for (std::size_t i = 0; i < config.stages.size(); ++i) {
    const StageParams& st = config.stages[i];
    const std::string key = fmt::format("stage[{}]", i);
    c.require(t.kind != Kind::none, key + ".at",
              [] { return std::string("measurement stages need a test: set test.type"); });
    if (st.kind == StageParams::Kind::strain) c.positive(st.value, key + ".value", "axial strain");
    if (st.kind == StageParams::Kind::pre_peak || st.kind == StageParams::Kind::post_peak)
      c.in_range(st.value, 0.0, 1.0, true, false, key + ".value", "fraction of the peak stress");
    names.push_back(st.name);
  }
  check_names(c, names, "stage");
}

void validate(const Config& config, const Checker& c) {
  const SampleParams& sample = config.sample;
  c.positive(sample.width, "sample.width", "m");
  c.positive(sample.height, "sample.height", "m");
  c.positive(sample.diameter, "sample.diameter", "m");
  c.positive(sample.thickness, "sample.thickness", "m");

  const PackingParams& packing = config.packing;
  c.positive(packing.radius, "packing.radius", "m");
  c.require(std::isfinite(packing.radius_ratio) && packing.radius_ratio >= 1.0,
            "packing.radius_ratio", [&] {
              return fmt::format("expected a number >= 1 (r_max/r_min), got {}",
                                 packing.radius_ratio);
            });
  c.toml_integer(packing.seed, "packing.seed");
  c.non_negative(packing.bond_gap_tolerance, "packing.bond_gap_tolerance",
                 "fraction of the mean radius");

  // The sample must hold at least one particle. Polydisperse radii are uniform in
  // [r_min, r_max] with mean `radius`, so r_max = 2 q r / (1 + q) for q = r_max/r_min.
  const bool poly = packing.kind == PackingParams::Kind::polydisperse;
  const double r_max =
      poly ? 2.0 * packing.radius_ratio * packing.radius / (1.0 + packing.radius_ratio)
           : packing.radius;
  const std::string particle =
      poly ? fmt::format("2 * r_max = {} m (packing.radius = {} m, radius_ratio = {})", 2.0 * r_max,
                         packing.radius, packing.radius_ratio)
           : fmt::format("2 * packing.radius = {} m", 2.0 * r_max);
  auto holds_a_particle = [&](double size, std::string_view key) {
    c.require(size >= 2.0 * r_max, key,
              [&] {
                return fmt::format(
                    "the sample is smaller than one particle: expected at least {}, got {}",
                    particle, size);
              },
              {"packing.radius", "packing.radius_ratio"});
  };
  if (sample.shape == SampleParams::Shape::rectangle) {
    holds_a_particle(sample.width, "sample.width");
    holds_a_particle(sample.height, "sample.height");
  } else {
    holds_a_particle(sample.diameter, "sample.diameter");
  }

  const MaterialParams& material = config.material;
  c.positive(material.density, "material.density", "kg/m^3");
  check_stiffness(c, material.contact.stiffness, "material.contact", "Pa", "N/m");
  c.non_negative(material.contact.friction, "material.contact.friction", "Coulomb coefficient");

  const BondParams& bond = material.bond;
  check_stiffness(c, bond.stiffness, "material.bond", "Pa", "Pa/m");
  c.positive(bond.tensile_strength, "material.bond.tensile_strength", "Pa");
  c.positive(bond.cohesion, "material.bond.cohesion", "Pa");
  c.in_range(bond.friction_angle_deg, 0.0, 90.0, false, false, "material.bond.friction_angle",
             "degrees");
  c.in_range(bond.radius_multiplier, 0.0, 1.0, true, true, "material.bond.radius_multiplier",
             "bond radius / min(r_i, r_j)");
  c.positive(bond.weibull_modulus, "material.bond.weibull_modulus", "Weibull shape");
  c.non_negative(bond.coefficient_of_variation, "material.bond.coefficient_of_variation",
                 "sd/mean");
  c.toml_integer(bond.scatter_seed, "material.bond.scatter_seed");

  std::vector<std::string> names;
  for (std::size_t i = 0; i < config.walls.size(); ++i) {
    const WallParams& w = config.walls[i];
    const std::string key = fmt::format("wall[{}]", i);
    c.finite(w.p1.x, key + ".p1", "m");
    c.finite(w.p1.y, key + ".p1", "m");
    c.finite(w.p2.x, key + ".p2", "m");
    c.finite(w.p2.y, key + ".p2", "m");
    c.finite(w.velocity.x, key + ".velocity", "m/s");
    c.finite(w.velocity.y, key + ".velocity", "m/s");
    c.require(!(w.p1 == w.p2), key + ".p2", [&] {
      return fmt::format("a wall needs two distinct end points: p2 equals p1 = [{}, {}]", w.p1.x,
                         w.p1.y);
    });
    c.non_negative(w.friction, key + ".friction", "Coulomb coefficient");
    names.push_back(w.name);
  }
  check_names(c, names, "wall");

  names.clear();
  for (std::size_t i = 0; i < config.grips.size(); ++i) {
    const GripParams& g = config.grips[i];
    const std::string key = fmt::format("grip[{}]", i);
    c.finite(g.y_min, key + ".y_min", "m");
    c.finite(g.y_max, key + ".y_max", "m");
    c.finite(g.x_min, key + ".x_min", "m");
    c.finite(g.x_max, key + ".x_max", "m");
    c.require(g.y_min < g.y_max, key + ".y_min", [&] {
      return fmt::format("expected y_min < y_max = {} m (an empty band), got {}", g.y_max, g.y_min);
    });
    c.require(g.x_min < g.x_max, key + ".x_min",
              [&] {
                return fmt::format("expected x_min < x_max = {} m (an empty band), got {}", g.x_max,
                                   g.x_min);
              },
              {key + ".x_max"});
    c.finite(g.velocity.x, key + ".velocity", "m/s");
    c.finite(g.velocity.y, key + ".velocity", "m/s");
    names.push_back(g.name);
  }
  check_names(c, names, "grip");

  const SolverParams& solver = config.solver;
  c.toml_integer(solver.steps, "solver.steps");
  c.in_range(solver.damping, 0.0, 1.0, false, false, "solver.damping", "local damping alpha");
  c.in_range(solver.safety, 0.0, 1.0, true, true, "solver.safety",
             "fraction of the critical time step");
  if (solver.time_step) c.positive(*solver.time_step, "solver.time_step", "s");
  c.positive(solver.skin, "solver.skin", "fraction of the mean radius");
  c.require(solver.threads >= 0, "solver.threads", [&] {
    return fmt::format("expected an integer >= 0 (0: OpenMP default), got {}", solver.threads);
  });
  c.require(!solver.density_scaling || solver.time_step.has_value(), "solver.density_scaling", [] {
    return std::string("density scaling needs the target time step: set solver.time_step");
  });
  c.require(solver.guard_interval >= 1, "solver.guard_interval", [&] {
    return fmt::format("expected an integer >= 1 (steps between divergence checks), got {}",
                       solver.guard_interval);
  });
  c.toml_integer(solver.guard_interval, "solver.guard_interval");

  c.toml_integer(config.output.vtk_interval, "output.vtk_interval");
  c.toml_integer(config.output.progress_interval, "output.progress_interval");
  c.toml_integer(config.output.aperture_interval, "output.aperture_interval");
  validate_test(c, config);
  validate_joint(c, config.material.joint);
  const MeasureParams& m = config.measure;
  for (double ratio : m.window_ratios) c.positive(ratio, "measure.window_ratios", "R_w / 2R");
  for (double ratio : m.map_ratios) c.positive(ratio, "measure.map_ratios", "R_w / 2R");
  c.require(count_rule_from_name(m.rule).has_value(), "measure.rule", [&] {
    std::string valid;
    for (const auto& n : count_rule_names()) valid += (valid.empty() ? "" : ", ") + std::string(n);
    return fmt::format("unknown counting rule '{}'; expected one of {}", m.rule, valid);
  });
  c.positive(m.spacing_factor, "measure.spacing_factor", "window spacing / R_w");
  c.non_negative(m.margin, "measure.margin", "mean particle diameters");
  c.non_negative(m.tolerance, "measure.tolerance", "relative length error");
  c.require(m.window_ratios.empty() || config.test.kind != TestParams::Kind::none,
            "measure.window_ratios", [] {
              return std::string(
                  "measurements are made at the measurement stages of a test: set test.type and "
                  "add [[stage]] tables");
            });
}

// `path` as an absolute path (a config read from a relative path gives relative ones).
std::string absolute_path(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::absolute(path, ec);
  return ec ? path : p.lexically_normal().string();
}

// A kind = "image" entry's values by the image pipeline's rules (the DFN parser checked keys
// and types), and that its image is a file: errors at the key, as the DFN parser's are.
// Decoding the image waits for the run.
void check_image_entry(const toml::table& entry, const DfnSpec& spec, const std::string& source) {
  const TomlTableReader r(entry, source, "[[dfn]]");
  try {
    check_image_settings(spec.image.settings);
  } catch (const ImageSettingError& e) {
    if (e.key().empty() || !r.has(e.key())) r.fail_table(e.what());
    r.fail(e.key(), e.rule());
  }
  std::error_code ec;
  const std::filesystem::path path(spec.image.path);
  if (std::filesystem::is_directory(path, ec))
    r.fail("path", fmt::format("'{}' is a directory, not an image", spec.image.path));
  if (!std::filesystem::is_regular_file(path, ec))
    r.fail("path", fmt::format("no such image file '{}'", spec.image.path));
  if (!std::ifstream(path, std::ios::binary))
    r.fail("path", fmt::format("cannot open image file '{}'", spec.image.path));
}

// Checks a [[dfn]] entry with the DFN parser and returns its TOML text (a [[dfn]] block) with
// the path of a file or an image made absolute, so that the resolved config works from any
// folder.
std::string resolved_dfn_entry(const toml::table& entry, const std::string& source) {
  const DfnSpec spec = parse_dfn_spec(entry, source);
  toml::table copy = entry;
  if (spec.kind == DfnSpec::Kind::file)
    copy.insert_or_assign("path", absolute_path(spec.file.path));
  if (spec.kind == DfnSpec::Kind::image) {
    check_image_entry(entry, spec, source);
    copy.insert_or_assign("path", absolute_path(spec.image.path));
  }
  // Formatted as a one-entry document so that sub-tables get their [dfn.x] headers.
  toml::array entries;
  entries.push_back(std::move(copy));
  toml::table document;
  document.insert("dfn", std::move(entries));
  std::ostringstream text;
  text << toml::toml_formatter(document);
  return text.str();
}

}  // namespace

Config parse_config(std::string_view toml_text, const std::string& source_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    fail(source_name, position_of(e.source()), "",
         fmt::format("invalid TOML: {}", e.description()));
  }

  Context context{source_name, {}};
  Config config;
  config.source = source_name;
  Reader r(context, &root, "");
  parse_sample(r.table("sample"), config.sample);
  parse_packing(r.table("packing"), config.packing);
  parse_material(r.table("material"), config.material);
  for (Reader& wall : r.tables("wall"))
    config.walls.push_back(parse_wall(wall, config.walls.size()));
  for (Reader& grip : r.tables("grip"))
    config.grips.push_back(parse_grip(grip, config.grips.size()));
  parse_solver(r.table("solver"), config.solver);
  parse_output(r.table("output"), config.output);
  parse_test(r.table("test"), config.test);
  parse_measure(r.table("measure"), config.measure);
  for (Reader& stage : r.tables("stage"))
    config.stages.push_back(parse_stage(stage, config.stages.size()));
  for (const toml::table* entry : r.raw_tables("dfn")) {
    config.dfn.push_back(resolved_dfn_entry(*entry, source_name));
    config.dfn_lines.push_back(entry->source().begin.line);
  }
  r.reject_unknown();

  validate(config, Checker(source_name, &context.locations));
  return config;
}

void validate_config(const Config& config, const std::string& source_name) {
  validate(config, Checker(source_name, nullptr));
}

Config load_config_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(fmt::format("cannot open config file '{}': it is a directory", path));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("cannot open config file '{}'", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(fmt::format("cannot read config file '{}'", path));
  return parse_config(text.str(), path);
}

}  // namespace demdfn
