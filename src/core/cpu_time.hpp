// CPU time of the calling thread, for reporting what a step of the work cost (measurements
// of a stage, for example) independently of what other threads and processes do meanwhile.
#pragma once
#include <ctime>

namespace demdfn {

inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace demdfn
