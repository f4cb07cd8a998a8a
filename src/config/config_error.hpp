// The one error format of configurations: "SOURCE:LINE:COLUMN: KEY: RULE", e.g.
//   hex.toml:12:11: material.density: expected a positive number (kg/m^3), got -3
// The position is left out when unknown (a configuration made in code: "SOURCE: KEY: RULE"),
// the key when the rule is about the document (a syntax error). Every error of the reader,
// the parser and the validator is a ConfigError, which keeps the parts apart for callers that
// report them their own way (a binding).
#pragma once
#include <string>
#include <string_view>

#include "config/config_value.hpp"
#include "core/error.hpp"

namespace demdfn {

class ConfigError : public Error {
 public:
  ConfigError(std::string source, ValuePosition at, std::string key, std::string rule);
  const std::string& source() const { return source_; }
  ValuePosition position() const { return at_; }
  const std::string& key() const { return key_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string source_;
  ValuePosition at_;
  std::string key_;
  std::string rule_;
};

// The message of a ConfigError with these parts.
std::string config_message(std::string_view source, ValuePosition at, std::string_view key,
                           std::string_view rule);

[[noreturn]] void fail_config(const std::string& source, ValuePosition at, std::string_view key,
                              std::string_view rule);

}  // namespace demdfn
