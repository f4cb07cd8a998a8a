#include "io/durable_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace demdfn {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& path, std::string_view doing, int err) {
  throw Error(fmt::format("cannot write '{}': {}: {}", path.string(), doing, std::strerror(err)));
}

fs::path folder_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

void make_output_folder(const fs::path& dir, std::string_view what) {
  if (dir.empty()) throw Error(fmt::format("no {} given (an empty path)", what));
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw Error(
        fmt::format("{}: exists and is not a folder (the {} must be a folder, new or "
                    "existing)",
                    dir.string(), what));
  fs::create_directories(dir, ec);
  if (ec)
    throw Error(fmt::format("{}: cannot create the {}: {}", dir.string(), what, ec.message()));
}

void write_file_durably(const fs::path& path, std::initializer_list<std::string_view> parts) {
  fs::path tmp = path;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create the temporary file", errno);
  for (std::string_view part : parts) {
    const char* p = part.data();
    std::size_t left = part.size();
    while (left > 0) {
      const ssize_t n = ::write(fd, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int err = n < 0 ? errno : EIO;
        ::close(fd);
        ::unlink(tmp.c_str());
        fail(path, "write failed (disk full?)", err);
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, "flushing to the disk failed", err);
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "cannot move the file into place", err);
  }
  sync_path(folder_of(path));
}

void sync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot open it to flush it", errno);
  // EINVAL: the file system does not sync this kind of file (nothing to flush).
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd);
    fail(path, "flushing to the disk failed", err);
  }
  ::close(fd);
}

void sync_tree(const fs::path& dir) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    if (fs::is_regular_file(st) || fs::is_directory(st)) sync_path(it->path());
  }
  if (ec) throw Error(fmt::format("cannot flush '{}': {}", dir.string(), ec.message()));
  sync_path(dir);
}

}  // namespace demdfn
