// Internal: typed, located reading of one TOML table (toml++), shared by the [[dfn]] parser
// and usable by the run-configuration parser. Every message names the file, line, column,
// table and key, and the rule broken: "cfg.toml: line 3, column 10: [[dfn]] length: must be > 0".
#pragma once
#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/vec2.hpp"

namespace demdfn {

// Reads typed values from one TOML table; every message names file, line, column and key.
class TomlTableReader {
 public:
  TomlTableReader(const toml::table& t, std::string source, std::string prefix)
      : t_(t), source_(std::move(source)), prefix_(std::move(prefix)) {}

  [[noreturn]] void fail_node(const toml::node& n, std::string_view key,
                              const std::string& rule) const {
    const auto& b = n.source().begin;
    throw Error(fmt::format("{}: line {}, column {}: {} {}: {}", source_, b.line, b.column, prefix_,
                            key, rule));
  }
  [[noreturn]] void fail(std::string_view key, const std::string& rule) const {
    if (const toml::node* n = t_.get(key)) fail_node(*n, key, rule);
    fail_table(fmt::format("{}: {}", key, rule));
  }
  [[noreturn]] void fail_table(const std::string& rule) const {
    const auto& b = t_.source().begin;
    throw Error(
        fmt::format("{}: line {}, column {}: {}: {}", source_, b.line, b.column, prefix_, rule));
  }

  bool has(std::string_view key) const { return t_.contains(key); }

  std::optional<double> number(std::string_view key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    double v;
    if (auto f = n->as_floating_point())
      v = f->get();
    else if (auto i = n->as_integer())
      v = static_cast<double>(i->get());
    else
      fail_node(*n, key, fmt::format("expected a number, found a {}", type_name(*n)));
    if (!std::isfinite(v)) fail_node(*n, key, "expected a finite number");
    return v;
  }
  double number_required(std::string_view key, const std::string& what) const {
    const auto v = number(key);
    if (!v) fail_table(fmt::format("missing key '{}' ({})", key, what));
    return *v;
  }
  std::optional<double> positive(std::string_view key) const {
    const auto v = number(key);
    if (v && !(*v > 0.0)) fail(key, fmt::format("must be > 0, found {}", *v));
    return v;
  }
  std::optional<double> non_negative(std::string_view key) const {
    const auto v = number(key);
    if (v && !(*v >= 0.0)) fail(key, fmt::format("must be >= 0, found {}", *v));
    return v;
  }
  std::optional<std::int64_t> integer(std::string_view key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (auto i = n->as_integer()) return i->get();
    fail_node(*n, key, fmt::format("expected an integer, found a {}", type_name(*n)));
  }
  std::optional<bool> boolean(std::string_view key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (auto b = n->as_boolean()) return b->get();
    fail_node(*n, key, fmt::format("expected true or false, found a {}", type_name(*n)));
  }
  std::optional<std::string> string(std::string_view key) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    if (auto s = n->as_string()) return s->get();
    fail_node(*n, key, fmt::format("expected a string, found a {}", type_name(*n)));
  }
  std::optional<std::vector<double>> numbers(std::string_view key, std::size_t count,
                                             const char* shape) const {
    const toml::node* n = t_.get(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a || a->size() != count)
      fail_node(*n, key, fmt::format("expected an array of {} numbers {}", count, shape));
    return array_numbers(*a, key, shape);
  }
  std::vector<double> array_numbers(const toml::array& a, std::string_view key,
                                    const char* shape) const {
    std::vector<double> out;
    for (const toml::node& e : a) {
      if (auto f = e.as_floating_point())
        out.push_back(f->get());
      else if (auto i = e.as_integer())
        out.push_back(static_cast<double>(i->get()));
      else
        fail_node(e, key, fmt::format("expected numbers {}, found a {}", shape, type_name(e)));
      if (!std::isfinite(out.back())) fail_node(e, key, "expected finite numbers");
    }
    return out;
  }
  std::optional<Vec2> point(std::string_view key) const {
    const auto v = numbers(key, 2, "[x, y]");
    if (!v) return std::nullopt;
    return Vec2{(*v)[0], (*v)[1]};
  }
  const toml::table* table(std::string_view key) const {
    const toml::node* n = t_.get(key);
    if (!n) return nullptr;
    if (auto tb = n->as_table()) return tb;
    fail_node(*n, key, fmt::format("expected a table, found a {}", type_name(*n)));
  }
  const toml::node* node(std::string_view key) const { return t_.get(key); }

  // Rejects every key not in `allowed`; `hint(key)` may explain a key that belongs elsewhere.
  template <class Hint>
  void only(const std::vector<std::string_view>& allowed, Hint hint) const {
    for (const auto& [k, v] : t_) {
      const std::string_view key = k.str();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string extra = hint(key);
      std::string list;
      for (auto a : allowed) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
      fail_node(v, key, extra.empty() ? fmt::format("unknown key; allowed here: {}", list) : extra);
    }
  }
  void only(const std::vector<std::string_view>& allowed) const {
    only(allowed, [](std::string_view) { return std::string(); });
  }

  const std::string& source() const { return source_; }
  const std::string& prefix() const { return prefix_; }
  std::size_t line() const { return t_.source().begin.line; }

 private:
  static const char* type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "string";
      case toml::node_type::integer:
        return "integer";
      case toml::node_type::floating_point:
        return "float";
      case toml::node_type::boolean:
        return "boolean";
      case toml::node_type::array:
        return "array";
      case toml::node_type::table:
        return "table";
      default:
        return "date/time";
    }
  }
  const toml::table& t_;
  std::string source_, prefix_;
};

}  // namespace demdfn
