// Resource limits checked before work: memory for what a command is about to allocate, and
// the number of threads. A command estimates what it will build (particles and bonds,
// windows, pixels) and asks `require_memory` before allocating; beyond the limit it stops
// with the estimate in the message instead of growing until the machine runs out.
//
// The memory limit is 3/4 of the machine's memory (the smaller of the physical memory and
// the cgroup limit, when the process runs in one); `set_memory_limit` (the `--memory-limit`
// option, `solver.memory_limit` in a config) replaces it. The thread bound is 4 x the cores
// the machine has, at most 1024 (more threads than that only slow a run down: each step's
// loops wait for every thread).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace demdfn {

// An estimate beyond a limit; what() holds the whole message, the parts stay apart for
// callers that report them their own way (a binding).
class ResourceError : public Error {
 public:
  ResourceError(const std::string& message, double needed_bytes, double limit_bytes)
      : Error(message), needed_(needed_bytes), limit_(limit_bytes) {}
  double needed_bytes() const { return needed_; }
  double limit_bytes() const { return limit_; }

 private:
  double needed_ = 0.0, limit_ = 0.0;
};

// The machine's memory in bytes (physical memory, or the cgroup limit when lower).
double machine_memory_bytes();
// The default limit: kDefaultMemoryShare of machine_memory_bytes().
inline constexpr double kDefaultMemoryShare = 0.75;
double default_memory_limit();
// "3/4 of the machine's memory": the default as messages, help and docs state it.
std::string default_memory_limit_text();
// The limit in force: the one set, else the default.
double memory_limit();
// 0 restores the default; otherwise bytes, > 0 and finite (checked by the caller's rule).
void set_memory_limit(double bytes);
// The config's solver.memory_limit (0: none); --memory-limit, when given, wins over it.
void set_config_memory_limit(double bytes);
// Where the limit in force came from, for messages: "3/4 of this machine's 23.4 GiB" or
// "set to 2 GiB".
std::string memory_limit_origin();

// "1.5 GiB", "320 MiB", "12 KiB", "800 bytes".
std::string format_bytes(double bytes);
// "1,234,567" for counts in messages; values beyond 1e15 in scientific notation.
std::string format_count(double count);

// Throws ResourceError when `bytes` exceeds memory_limit():
//   "<what> needs about <bytes> (<detail>), more than the memory limit of <limit> (<origin>);
//    <advice>, or raise the limit with --memory-limit (solver.memory_limit in a config)"
void require_memory(std::string_view what, double bytes, std::string_view detail,
                    std::string_view advice);

// The most threads any machine is given (solver.threads' domain); max_threads() is the
// bound of this machine.
inline constexpr int kThreadBound = 1024;
// The largest thread count accepted here: 4 x the cores, at most kThreadBound.
int max_threads();

}  // namespace demdfn
