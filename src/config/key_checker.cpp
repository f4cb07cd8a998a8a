#include "config/key_checker.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "config/config_error.hpp"

namespace demdfn {

KeyLocation KeyChecker::locate(std::string_view key,
                               std::initializer_list<std::string_view> also) const {
  if (locations_ == nullptr) return {source_, {}};
  if (auto it = locations_->find(key); it != locations_->end()) return it->second;
  for (std::string_view k : also)
    if (auto it = locations_->find(k); it != locations_->end()) return it->second;
  std::string_view parent = key;
  while (!parent.empty()) {
    const std::size_t cut = parent.find_last_of(".[");
    parent = parent.substr(0, cut == std::string_view::npos ? 0 : cut);
    if (auto it = locations_->find(parent); it != locations_->end()) return it->second;
  }
  return {source_, {}};
}

void KeyChecker::fail(std::string_view key, std::string_view rule,
                      std::initializer_list<std::string_view> also) const {
  const KeyLocation at = locate(key, also);
  fail_config(at.source, at.at, key, rule);
}

void KeyChecker::require(bool ok, std::string_view key, const std::function<std::string()>& rule,
                         std::initializer_list<std::string_view> also) const {
  if (!ok) fail(key, rule(), also);
}

void KeyChecker::check_value(std::string_view name, std::string_view path, KeyType type,
                             const NumberDomain& domain, std::optional<std::int64_t> min_integer,
                             std::optional<std::int64_t> max_integer,
                             std::string_view min_integer_what, std::string_view what,
                             const ConfigValue& value) const {
  const std::string key = path.empty() ? std::string(name) : fmt::format("{}.{}", path, name);
  auto check_number = [&](double v) {
    require(domain.holds(v), key,
            [&] { return fmt::format("{}, got {}", domain.expected(what), v); });
  };
  switch (type) {
    case KeyType::number:
      if (value.is_number()) check_number(value.as_double());  // (a table in its place: length)
      break;
    case KeyType::numbers:
    case KeyType::point:
      for (const ConfigValue& item : value.items) check_number(item.as_double());
      break;
    case KeyType::count: {
      constexpr auto max = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
      // A count beyond the TOML range is carried as its decimal text.
      require(value.type == ConfigValue::Type::integer, key, [&] {
        return fmt::format("expected an integer <= {} (TOML integers are 64-bit signed), got {}",
                           max, value.string);
      });
      [[fallthrough]];
    }
    case KeyType::int32: {
      // "(steps)": the bound's meaning, else the key's unit; nothing when neither is given.
      const std::string_view meaning = min_integer_what.empty() ? what : min_integer_what;
      const std::string shown = meaning.empty() ? "" : fmt::format(" ({})", meaning);
      if (max_integer)
        require(value.integer >= min_integer.value_or(0) && value.integer <= *max_integer, key,
                [&] {
                  return fmt::format("expected an integer in [{}, {}]{}, got {}",
                                     min_integer.value_or(0), *max_integer, shown, value.integer);
                });
      else if (min_integer)
        require(value.integer >= *min_integer, key, [&] {
          return fmt::format("expected an integer >= {}{}, got {}", *min_integer, shown,
                             value.integer);
        });
      break;
    }
    default:
      break;
  }
}

}  // namespace demdfn
