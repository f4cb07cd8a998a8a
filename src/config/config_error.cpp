#include "config/config_error.hpp"

#include <fmt/format.h>

namespace demdfn {

std::string config_message(std::string_view source, ValuePosition at, std::string_view key,
                           std::string_view rule) {
  std::string where(source);
  if (at.line != 0) where += fmt::format(":{}:{}", at.line, at.column);
  if (key.empty()) return fmt::format("{}: {}", where, rule);
  return fmt::format("{}: {}: {}", where, key, rule);
}

ConfigError::ConfigError(std::string source, ValuePosition at, std::string key, std::string rule)
    : Error(config_message(source, at, key, rule)),
      source_(std::move(source)),
      at_(at),
      key_(std::move(key)),
      rule_(std::move(rule)) {}

void fail_config(const std::string& source, ValuePosition at, std::string_view key,
                 std::string_view rule) {
  throw ConfigError(source, at, std::string(key), std::string(rule));
}

}  // namespace demdfn
