// Thread control. Every parallel loop in demdfn writes only to slots it owns, so results
// do not depend on the number of threads; this header only sets and reports that number.
#pragma once

namespace demdfn {

// Loops shorter than this run on one thread: below it, waking threads costs more than the
// loop (a choice of speed only; results are the same either way). Tests lower it to 0 to
// exercise the threaded paths on small models.
unsigned long parallel_min();
void set_parallel_min(unsigned long items);

// Sets the number of OpenMP threads; 0 keeps the runtime default (OMP_NUM_THREADS or cores).
// Throws demdfn::Error beyond max_threads() (core/resources.hpp): thousands of threads do
// not make a run faster, and the runtime may fail to create them.
void set_thread_count(int threads);
int thread_count();

}  // namespace demdfn
