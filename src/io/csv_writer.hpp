// A small CSV writer: one header line, then rows of numbers and text (RFC 4180 quoting).
// Doubles are written in the shortest form that reads back to the same bits (fmt "{}"),
// so a table can be reloaded exactly; non-finite values are written as nan, inf, -inf.
// Every failure (cannot open, short write, wrong number of fields) throws demdfn::Error
// naming the file.
#pragma once
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace demdfn {

class CsvWriter {
 public:
  // Creates (truncates) the file and writes the header. The folder must exist.
  CsvWriter(std::filesystem::path path, std::vector<std::string> columns);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  // Closes the file if close() was not called; errors are then swallowed, so call close().
  ~CsvWriter();

  // Appends fields to the current row.
  void field(double value);
  void field(std::string_view text);
  void field(const char* text) { field(std::string_view(text)); }
  void field(const std::string& text) { field(std::string_view(text)); }
  template <std::integral T>
  void field(T value) {
    if constexpr (std::is_signed_v<T>)
      field_integer(static_cast<std::int64_t>(value));
    else
      field_unsigned(static_cast<std::uint64_t>(value));
  }
  // Ends the current row; throws if it does not have one field per column (the row is then
  // dropped and the writer can go on).
  void end_row();

  // One whole row.
  template <class... T>
  void row(const T&... values) {
    (field(values), ...);
    end_row();
  }

  // Flushes and closes; throws if anything could not be written.
  void close();

  const std::filesystem::path& path() const { return path_; }
  std::size_t columns() const { return columns_.size(); }
  std::size_t rows_written() const { return rows_; }

  // The text written for a double and for a text field (quoted when needed).
  static std::string format_double(double value);
  static std::string quote(std::string_view text);

 private:
  void field_integer(std::int64_t value);
  void field_unsigned(std::uint64_t value);
  void begin_field();
  void flush_buffer();

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::string buffer_;
  std::size_t row_start_ = 0;  // where the current row begins in buffer_
  std::size_t fields_in_row_ = 0;
  std::size_t rows_ = 0;
  bool closed_ = false;
};

// Whole-file writes shared by the io writers: the text goes to "<path>.tmp" first and is
// renamed over `path` once complete, so a reader (or an interrupted run) never sees a
// half-written file. Throws demdfn::Error naming `path` on failure.
void write_text_file(const std::filesystem::path& path, std::string_view text);

}  // namespace demdfn
