// Builders of key descriptors (descriptor.hpp) for the member types of the parameter structs:
// each takes the key's name, how to reach the member (a member pointer or a lambda taking the
// struct and returning the member), its domain and its texts.
#pragma once
#include <fmt/format.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "config/config_value.hpp"
#include "config/descriptor.hpp"
#include "config/key_reader.hpp"
#include "core/vec2.hpp"

namespace demdfn {

// The texts of a key (designated initializers, in this order).
struct KeyText {
  std::string unit{};    // docs' Unit column
  std::string doc{};     // docs' Rule column (after the domain)
  std::string note{};    // resolved config: comment after the value
  std::string what{};    // messages: what the value is (default: unit)
  std::string absent{};  // an optional key: what its absence means
  // Resolved config: the comment written for an absent optional key (default: "KEY absent:
  // ABSENT"); "-": none.
  std::string absent_comment{};
};

namespace key_detail {

template <class S>
Key<S> make(std::string name, KeyType type, KeyText text) {
  Key<S> k;
  k.name = std::move(name);
  k.type = type;
  k.unit = std::move(text.unit);
  k.doc = std::move(text.doc);
  k.note = std::move(text.note);
  k.what = std::move(text.what);
  k.absent = std::move(text.absent);
  if (text.absent_comment == "-")
    k.absent_comment.clear();
  else if (!text.absent_comment.empty())
    k.absent_comment = std::move(text.absent_comment);
  else if (!k.absent.empty())
    k.absent_comment = fmt::format("{} absent: {}", k.name, k.absent);
  return k;
}

inline ConfigValue count_value(std::uint64_t v) {
  if (v <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    return ConfigValue::of(static_cast<std::int64_t>(v));
  ConfigValue big;  // beyond TOML's integers: the validator reports it with this text
  big.type = ConfigValue::Type::other;
  big.string = fmt::format("{}", v);
  return big;
}

inline ConfigValue point_value(Vec2 p) {
  return ConfigValue::array({ConfigValue::of(p.x), ConfigValue::of(p.y)});
}

}  // namespace key_detail

template <class S, class A>
Key<S> number_key(std::string name, A access, NumberDomain domain, KeyText text) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::number, std::move(text));
  k.domain = domain;
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.number(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    return ConfigValue::of(static_cast<double>(std::invoke(access, s)));
  };
  return k;
}

// A number that may be absent (std::optional<double>).
template <class S, class A>
Key<S> optional_number_key(std::string name, A access, NumberDomain domain, KeyText text) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::number, std::move(text));
  k.domain = domain;
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.number(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    const std::optional<double>& v = std::invoke(access, s);
    if (!v) return std::nullopt;
    return ConfigValue::of(*v);
  };
  return k;
}

// An integer >= min (std::uint64_t); `min_what` names the meaning in messages when min > 0.
template <class S, class A>
Key<S> count_key(std::string name, A access, KeyText text, std::uint64_t min = 0,
                 std::string min_what = {}) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::count, std::move(text));
  if (min > 0) k.min_integer = static_cast<std::int64_t>(min);
  k.min_integer_what = std::move(min_what);
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.count(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    return key_detail::count_value(std::invoke(access, s));
  };
  return k;
}

// A 32-bit integer (int), at least `min` when given.
template <class S, class A>
Key<S> int32_key(std::string name, A access, KeyText text, std::optional<std::int32_t> min = {},
                 std::string min_what = {}) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::int32, std::move(text));
  if (min) k.min_integer = *min;
  k.min_integer_what = std::move(min_what);
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.int32(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    return ConfigValue::of(static_cast<std::int64_t>(std::invoke(access, s)));
  };
  return k;
}

// A count or int32 key with an upper bound too: its domain is [min, max].
template <class S>
Key<S> with_max(Key<S> k, std::int64_t max) {
  k.max_integer = max;
  return k;
}

template <class S, class A>
Key<S> bool_key(std::string name, A access, KeyText text) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::boolean, std::move(text));
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.boolean(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    return ConfigValue::of(static_cast<bool>(std::invoke(access, s)));
  };
  return k;
}

template <class S, class A>
Key<S> string_key(std::string name, A access, KeyText text) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::string, std::move(text));
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.string(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    return ConfigValue::of(std::string(std::invoke(access, s)));
  };
  return k;
}

template <class S, class A>
Key<S> point_key(std::string name, A access, KeyText text) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::point, std::move(text));
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.point(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    return key_detail::point_value(std::invoke(access, s));
  };
  return k;
}

// A point that may be absent (std::optional<Vec2>).
template <class S, class A>
Key<S> optional_point_key(std::string name, A access, KeyText text) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::point, std::move(text));
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.point(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    const std::optional<Vec2>& p = std::invoke(access, s);
    if (!p) return std::nullopt;
    return key_detail::point_value(*p);
  };
  return k;
}

template <class S, class A>
Key<S> numbers_key(std::string name, A access, NumberDomain domain, KeyText text) {
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::numbers, std::move(text));
  k.domain = domain;
  k.read = [access, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = r.numbers(v, n);
  };
  k.get = [access](const S& s) -> std::optional<ConfigValue> {
    std::vector<ConfigValue> items;
    for (double x : std::invoke(access, s)) items.push_back(ConfigValue::of(x));
    return ConfigValue::array(std::move(items));
  };
  return k;
}

// One of `values`, spelled by `name_of` (the stage's own names). The note defaults to the
// names: "\"a\" | \"b\"".
template <class S, class E, class A, class Names>
Key<S> choice_key(std::string name, A access, std::vector<E> values, Names name_of, KeyText text) {
  std::vector<std::string> names;
  for (E v : values) names.emplace_back(name_of(v));
  if (text.note.empty()) {
    for (const std::string& n : names)
      text.note += fmt::format("{}\"{}\"", text.note.empty() ? "" : " | ", n);
  } else if (text.note[0] == '+') {  // "+ (more)": the names, then the rest
    std::string rest = text.note.substr(1);
    text.note.clear();
    for (const std::string& n : names)
      text.note += fmt::format("{}\"{}\"", text.note.empty() ? "" : " | ", n);
    text.note += rest;
  }
  Key<S> k = key_detail::make<S>(std::move(name), KeyType::choice, std::move(text));
  k.choices = names;
  k.read = [access, values, names, n = k.name](S& s, const ConfigValue& v, KeyReader& r) {
    std::invoke(access, s) = values[r.choice(v, n, names)];
  };
  k.get = [access, name_of](const S& s) -> std::optional<ConfigValue> {
    return ConfigValue::of(std::string(name_of(std::invoke(access, s))));
  };
  return k;
}

}  // namespace demdfn
