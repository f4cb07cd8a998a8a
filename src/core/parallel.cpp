#include "core/parallel.hpp"

#include <fmt/format.h>
#include <omp.h>

#include "core/error.hpp"
#include "core/resources.hpp"

namespace demdfn {

namespace {
unsigned long parallel_min_items = 2048;
}

unsigned long parallel_min() {
  return parallel_min_items;
}
void set_parallel_min(unsigned long items) {
  parallel_min_items = items;
}

void set_thread_count(int threads) {
  if (threads < 0 || threads > max_threads())
    throw Error(
        fmt::format("threads: expected an integer in [0, {}] (0: all cores; at most 4 x "
                    "this machine's cores), got {}",
                    max_threads(), threads));
  if (threads > 0) omp_set_num_threads(threads);
}

int thread_count() {
  return omp_get_max_threads();
}

}  // namespace demdfn
