#include "option_rules.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>

#include "core/resources.hpp"

namespace demdfn::cli {

namespace {

// The whole text as a finite number (a leading '+' allowed).
bool parse_strict(const std::string& text, double& out) {
  std::string_view t = text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && end == t.data() + t.size() && std::isfinite(out);
}

bool parse_strict(const std::string& text, std::int64_t& out) {
  std::string_view t = text;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && end == t.data() + t.size();
}

std::string shown(const std::string& text) {
  std::string s = text.substr(0, 40);
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return fmt::format("'{}'{}", s, text.size() > 40 ? "..." : "");
}

}  // namespace

CLI::Validator number(NumberDomain rule, const std::string& what) {
  return CLI::Validator(
      [rule, what](std::string& text) -> std::string {
        double v = 0.0;
        if (!parse_strict(text, v) || !rule.holds(v))
          return fmt::format("{}, got {}", rule.expected(what), shown(text));
        return {};
      },
      "NUMBER");
}

CLI::Validator number_text() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::string_view t = text;
        if (!t.empty() && t.front() == '+') t.remove_prefix(1);
        double v = 0.0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        const bool number = !t.empty() && end == t.data() + t.size() &&
                            (ec == std::errc() || ec == std::errc::result_out_of_range);
        return number ? std::string() : fmt::format("expected a number, got {}", shown(text));
      },
      "NUMBER");
}

CLI::Validator integer(std::int64_t lo, std::int64_t hi, const std::string& what) {
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        std::int64_t v = 0;
        if (parse_strict(text, v) && v >= lo && v <= hi) return {};
        const std::string range = hi == std::numeric_limits<std::int64_t>::max()
                                      ? fmt::format(">= {}", lo)
                                      : fmt::format("in [{}, {}]", lo, hi);
        return fmt::format("expected an integer {} ({}), got {}", range, what, shown(text));
      },
      "INTEGER");
}

CLI::Validator thread_count(const std::string& what) {
  return integer(0, max_threads(), what);
}

void add_memory_limit_option(CLI::App* command) {
  command
      ->add_option_function<double>(
          "--memory-limit", [](const double& bytes) { set_memory_limit(bytes); },
          "bytes a model, map or image may take (default: " + default_memory_limit_text() +
              "), e.g. "
              "32e9")
      ->check(positive("bytes"));
}

}  // namespace demdfn::cli
