// Helpers shared by the text readers (fracture files, the optimal-window table): reading a
// whole file, splitting it into numbered lines whatever the line endings (LF, CRLF or CR
// only) and a line into comma-separated fields, strict number parsing, and the
// "FILE: line L, column C: ..." message every reader uses.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace demdfn {

struct TextLine {
  std::string_view text;   // without the line ending
  std::size_t number = 0;  // 1-based
};

// Reads a file into memory; throws demdfn::Error naming the file if it is missing, a
// directory, empty or unreadable (io/input_file.hpp); `what` names the kind of file.
std::string read_text_file(const std::string& path, std::string_view what = "text file");

// Splits on LF, CRLF and lone CR; a UTF-8 byte-order mark at the start is dropped.
std::vector<TextLine> split_lines(std::string_view data);

struct CsvField {
  std::string_view text;  // trimmed of spaces and tabs
  std::size_t column;     // 1-based character position of the text in the line
};

// Splits a line at every comma (no quoting); "a,b," has three fields, the last empty.
std::vector<CsvField> split_csv_fields(std::string_view line);

// Parses the whole token as a finite double (a leading '+' is allowed); false otherwise.
bool parse_number(std::string_view token, double& out);
// Parses the whole token as a signed integer; false otherwise.
bool parse_integer(std::string_view token, std::int64_t& out);

std::string_view trim(std::string_view s);

// "source: line L, column C: message"
std::string located(const std::string& source, std::size_t line, std::size_t column,
                    const std::string& message);
// Shortens a token for an error message.
std::string quoted(std::string_view token);

}  // namespace demdfn
