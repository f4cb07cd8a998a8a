#include "core/resources.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

namespace demdfn {

namespace {

double set_limit = 0.0;     // --memory-limit; 0: none
double config_limit = 0.0;  // solver.memory_limit of the config in use; 0: none

// A cgroup's memory limit in bytes; 0 when there is none or it cannot be read.
double cgroup_limit() {
  for (const char* path :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(path);
    double v = 0.0;
    if (in >> v && v > 0.0) return v;  // "max" (no limit) fails to read as a number
  }
  return 0.0;
}

}  // namespace

double machine_memory_bytes() {
  static const double bytes = [] {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    double b = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page)
                                     : 4.0 * 1024 * 1024 * 1024;  // unknown: assume 4 GiB
    const double cg = cgroup_limit();
    if (cg > 0.0 && cg < b) b = cg;
    return b;
  }();
  return bytes;
}

double default_memory_limit() {
  return kDefaultMemoryShare * machine_memory_bytes();
}

namespace {

// kDefaultMemoryShare as a fraction of small integers ("3/4"), or its decimal.
std::string memory_share_text() {
  for (int d = 2; d <= 16; ++d) {
    const double n = kDefaultMemoryShare * d;
    if (n == std::floor(n)) return fmt::format("{}/{}", static_cast<int>(n), d);
  }
  return fmt::format("{}", kDefaultMemoryShare);
}

}  // namespace

std::string default_memory_limit_text() {
  return fmt::format("{} of the machine's memory", memory_share_text());
}

double memory_limit() {
  if (set_limit > 0.0) return set_limit;
  return config_limit > 0.0 ? config_limit : default_memory_limit();
}

void set_memory_limit(double bytes) {
  set_limit = bytes > 0.0 && std::isfinite(bytes) ? bytes : 0.0;
}

void set_config_memory_limit(double bytes) {
  config_limit = bytes > 0.0 && std::isfinite(bytes) ? bytes : 0.0;
}

std::string memory_limit_origin() {
  if (set_limit > 0.0) return "set by --memory-limit";
  if (config_limit > 0.0) return "set by solver.memory_limit";
  return fmt::format("{} of this machine's {}", memory_share_text(),
                     format_bytes(machine_memory_bytes()));
}

std::string format_bytes(double bytes) {
  static const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (!(bytes >= 1024.0)) return fmt::format("{:.0f} bytes", bytes);
  double v = bytes;
  int u = -1;
  while (v >= 1024.0 && u < 5) v /= 1024.0, ++u;
  if (v >= 1024.0) return fmt::format("{:.3g} bytes", bytes);
  return fmt::format("{:.3g} {}", v, units[u]);
}

std::string format_count(double count) {
  if (!(count < 1e15)) return fmt::format("{:.3g}", count);
  std::string digits = fmt::format("{:.0f}", count);
  std::string out;
  const std::size_t n = digits.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && (n - k) % 3 == 0) out += ',';
    out += digits[k];
  }
  return out;
}

void require_memory(std::string_view what, double bytes, std::string_view detail,
                    std::string_view advice) {
  const double limit = memory_limit();
  if (bytes <= limit) return;
  throw ResourceError(
      fmt::format("{} needs about {} ({}), more than the memory limit of {} ({}); {}, or raise "
                  "the limit with --memory-limit BYTES or solver.memory_limit",
                  what, format_bytes(bytes), detail, format_bytes(limit), memory_limit_origin(),
                  advice),
      bytes, limit);
}

int max_threads() {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::min(static_cast<unsigned>(kThreadBound), 4u * cores));
}

}  // namespace demdfn
