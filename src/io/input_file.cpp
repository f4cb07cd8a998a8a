#include "io/input_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/resources.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

// "a checkpoint file", "an image file"
std::string with_article(std::string_view what) {
  const bool vowel =
      !what.empty() && std::string_view("aeiou").find(what.front()) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", what);
}

}  // namespace

std::uintmax_t check_input_file(const std::string& path, std::string_view what, bool allow_empty) {
  if (path.empty()) throw Error(fmt::format("no {} given (an empty path)", what));
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw Error(fmt::format("{}: cannot read the {}: {}", path, what, ec.message()));
    throw Error(fmt::format("{}: no such {} (check the path)", path, what));
  }
  if (fs::is_directory(st))
    throw Error(fmt::format("{}: is a directory, not {}", path, with_article(what)));
  if (!fs::is_regular_file(st))
    throw Error(fmt::format("{}: is not a regular file (a device, pipe or socket), not {}", path,
                            with_article(what)));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error(fmt::format("{}: cannot read the {}: {}", path, what, ec.message()));
  if (size == 0 && !allow_empty)
    throw Error(fmt::format("{}: empty file (0 bytes), not {}", path, with_article(what)));
  return size;
}

namespace {

template <class Buffer>
Buffer read_all(const std::string& path, std::string_view what, bool allow_empty) {
  const std::uintmax_t size = check_input_file(path, what, allow_empty);
  require_memory(fmt::format("{}: reading the {}", path, what), static_cast<double>(size),
                 fmt::format("a file of {} bytes", size), "give a smaller file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw Error(fmt::format("{}: cannot open the {} for reading: {}", path, what,
                            err != 0 ? std::strerror(err) : "permission denied?"));
  }
  Buffer bytes(static_cast<std::size_t>(size), 0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw Error(fmt::format("{}: read error (the {} changed while it was read?)", path, what));
  return bytes;
}

}  // namespace

std::string read_input_text(const std::string& path, std::string_view what, bool allow_empty) {
  return read_all<std::string>(path, what, allow_empty);
}

std::vector<std::uint8_t> read_input_bytes(const std::string& path, std::string_view what) {
  return read_all<std::vector<std::uint8_t>>(path, what, false);
}

}  // namespace demdfn
