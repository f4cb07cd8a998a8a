#include "io/csv_writer.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace demdfn {

namespace {
constexpr std::size_t kFlushBytes = 1u << 20;
}

CsvWriter::CsvWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  if (columns_.empty()) throw Error(fmt::format("csv '{}': no columns given", path_.string()));
  errno = 0;
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const int err = errno;
    throw Error(fmt::format("cannot write '{}': {}", path_.string(),
                            err != 0 ? std::strerror(err) : "cannot open the file"));
  }
  for (const std::string& c : columns_) field(std::string_view(c));
  end_row();
  rows_ = 0;  // the header is not a row
}

CsvWriter::~CsvWriter() {
  if (closed_) return;
  try {
    close();
  } catch (...) {
    // Destructors must not throw; close() reports errors to callers that ask.
  }
}

std::string CsvWriter::format_double(double value) {
  return fmt::format("{}", value);
}

std::string CsvWriter::quote(std::string_view text) {
  const bool needs = text.find_first_of(",\"\r\n") != std::string_view::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!needs) return std::string(text);
  std::string s = "\"";
  for (char c : text) {
    if (c == '"') s += '"';
    s += c;
  }
  s += '"';
  return s;
}

void CsvWriter::begin_field() {
  if (closed_) throw Error(fmt::format("csv '{}': write after close", path_.string()));
  if (fields_in_row_ > 0) buffer_ += ',';
  ++fields_in_row_;
}

void CsvWriter::field(double value) {
  begin_field();
  fmt::format_to(std::back_inserter(buffer_), "{}", value);
}

void CsvWriter::field(std::string_view text) {
  begin_field();
  buffer_ += quote(text);
}

void CsvWriter::field_integer(std::int64_t value) {
  begin_field();
  fmt::format_to(std::back_inserter(buffer_), "{}", value);
}

void CsvWriter::field_unsigned(std::uint64_t value) {
  begin_field();
  fmt::format_to(std::back_inserter(buffer_), "{}", value);
}

void CsvWriter::end_row() {
  if (fields_in_row_ != columns_.size()) {
    const std::size_t given = fields_in_row_;
    buffer_.resize(row_start_);  // the rejected row is dropped; the writer stays usable
    fields_in_row_ = 0;
    throw Error(fmt::format("csv '{}': row {} has {} fields, the header has {} columns",
                            path_.string(), rows_ + 1, given, columns_.size()));
  }
  buffer_ += '\n';
  row_start_ = buffer_.size();
  fields_in_row_ = 0;
  ++rows_;
  if (buffer_.size() >= kFlushBytes) flush_buffer();
}

void CsvWriter::flush_buffer() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
  row_start_ = 0;
  if (!out_) throw Error(fmt::format("error writing '{}' (disk full?)", path_.string()));
}

void CsvWriter::close() {
  if (closed_) return;
  closed_ = true;
  if (fields_in_row_ != 0)
    throw Error(fmt::format("csv '{}': the last row was not ended", path_.string()));
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
  out_.close();
  if (!out_) throw Error(fmt::format("error writing '{}' (disk full?)", path_.string()));
}

void write_text_file(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const int err = errno;
      throw Error(fmt::format("cannot write '{}': {}", path.string(),
                              err != 0 ? std::strerror(err) : "cannot open the file"));
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw Error(fmt::format("error writing '{}' (disk full?)", path.string()));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw Error(fmt::format("cannot write '{}': {}", path.string(), ec.message()));
  }
}

}  // namespace demdfn
