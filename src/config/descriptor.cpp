#include "config/descriptor.hpp"

#include <fmt/format.h>

#include <cmath>

namespace demdfn {

bool NumberDomain::holds(double v) const {
  if (!std::isfinite(v)) return false;
  switch (kind) {
    case Kind::finite:
      return true;
    case Kind::positive:
      return v > 0.0;
    case Kind::non_negative:
      return v >= 0.0;
    case Kind::at_least:
      return v >= lo;
    case Kind::range:
      return (open_low ? v > lo : v >= lo) && (closed_high ? v <= hi : v < hi);
  }
  return false;
}

std::string NumberDomain::expected(std::string_view what) const {
  const std::string meaning = what.empty() ? std::string() : fmt::format(" ({})", what);
  switch (kind) {
    case Kind::finite:
      return fmt::format("expected a finite number{}", meaning);
    case Kind::positive:
      return fmt::format("expected a positive number{}", meaning);
    case Kind::non_negative:
      return fmt::format("expected a number >= 0{}", meaning);
    case Kind::at_least:
      return fmt::format("expected a number >= {}{}", lo, meaning);
    case Kind::range:
      return fmt::format("expected a number in {}{}, {}{}{}", open_low ? '(' : '[', lo, hi,
                         closed_high ? ']' : ')', meaning);
  }
  return {};
}

std::string NumberDomain::text() const {
  switch (kind) {
    case Kind::finite:
      return {};
    case Kind::positive:
      return "> 0";
    case Kind::non_negative:
      return ">= 0";
    case Kind::at_least:
      return fmt::format(">= {}", lo);
    case Kind::range:
      return fmt::format("in {}{}, {}{}", open_low ? '(' : '[', lo, hi, closed_high ? ']' : ')');
  }
  return {};
}

std::string_view to_string(KeyType type) {
  switch (type) {
    case KeyType::number:
      return "number";
    case KeyType::count:
      return "integer";
    case KeyType::int32:
      return "integer";
    case KeyType::integer:
      return "integer";
    case KeyType::boolean:
      return "boolean";
    case KeyType::string:
      return "string";
    case KeyType::choice:
      return "choice";
    case KeyType::point:
      return "point";
    case KeyType::numbers:
      return "numbers";
    case KeyType::table:
      return "table";
    case KeyType::tables:
      return "tables";
  }
  return "?";
}

}  // namespace demdfn
