// The validator's view of a typed configuration: each rule failed is reported at the position
// where the parser saw the key (or the first of some related keys, or the nearest enclosing
// table that was written), or without a position for a configuration made in code.
#pragma once
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "config/descriptor.hpp"
#include "config/key_reader.hpp"

namespace demdfn {

class KeyChecker {
 public:
  // `locations` may be null (no positions); `source` names the configuration otherwise.
  KeyChecker(std::string source, const KeyLocations* locations)
      : source_(std::move(source)), locations_(locations) {}

  // Fails with `rule` at `key` (or the first written of `also`) unless `ok`.
  void require(bool ok, std::string_view key, const std::function<std::string()>& rule,
               std::initializer_list<std::string_view> also = {}) const;
  [[noreturn]] void fail(std::string_view key, std::string_view rule,
                         std::initializer_list<std::string_view> also = {}) const;

  // The domain check of one key's value (section_io.hpp's check_section calls it).
  void check_value(std::string_view name, std::string_view path, KeyType type,
                   const NumberDomain& domain, std::optional<std::int64_t> min_integer,
                   std::optional<std::int64_t> max_integer, std::string_view min_integer_what,
                   std::string_view what, const ConfigValue& value) const;

  const std::string& source() const { return source_; }

 private:
  KeyLocation locate(std::string_view key, std::initializer_list<std::string_view> also) const;

  std::string source_;
  const KeyLocations* locations_;
};

}  // namespace demdfn
