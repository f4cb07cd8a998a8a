// Text input helpers for the fracture readers.
#include "dfn/text_input.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "io/input_file.hpp"

namespace demdfn {

std::string read_text_file(const std::string& path, std::string_view what) {
  return read_input_text(path, what);
}

std::vector<TextLine> split_lines(std::string_view data) {
  if (data.size() >= 3 && data.substr(0, 3) == "\xEF\xBB\xBF") data.remove_prefix(3);
  std::vector<TextLine> lines;
  std::size_t start = 0, number = 1;
  for (std::size_t k = 0; k < data.size(); ++k) {
    const char c = data[k];
    if (c != '\n' && c != '\r') continue;
    lines.push_back({data.substr(start, k - start), number++});
    if (c == '\r' && k + 1 < data.size() && data[k + 1] == '\n') ++k;
    start = k + 1;
  }
  if (start < data.size()) lines.push_back({data.substr(start), number});
  return lines;
}

std::vector<CsvField> split_csv_fields(std::string_view line) {
  std::vector<CsvField> out;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= line.size(); ++k) {
    if (k == line.size() || line[k] == ',') {
      const std::string_view raw = line.substr(start, k - start);
      std::size_t lead = 0;
      while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
      out.push_back({trim(raw), start + lead + 1});
      start = k + 1;
    }
  }
  return out;
}

bool parse_number(std::string_view token, double& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, out);
  if (ec != std::errc() || ptr != last) return false;
  return std::isfinite(out);
}

bool parse_integer(std::string_view token, std::int64_t& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, out);
  return ec == std::errc() && ptr == last;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string located(const std::string& source, std::size_t line, std::size_t column,
                    const std::string& message) {
  return fmt::format("{}: line {}, column {}: {}", source, line, column, message);
}

std::string quoted(std::string_view token) {
  std::string s(token.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  if (token.size() > 40) s += "...";
  return "'" + s + "'";
}

}  // namespace demdfn
