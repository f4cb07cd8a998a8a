// Thread control. Every parallel loop in demdfn writes only to slots it owns, so results
// do not depend on the number of threads; this header only sets and reports that number.
#pragma once

namespace demdfn {

// Sets the number of OpenMP threads; 0 keeps the runtime default (OMP_NUM_THREADS or cores).
void set_thread_count(int threads);
int thread_count();

}  // namespace demdfn
