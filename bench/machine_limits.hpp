// What this machine can do, measured in the same run as the step (bench/roofline.cpp): the
// memory bandwidth of a STREAM-like triad and the peak rate of floating-point additions and
// multiplications on each kernel path's registers.
#pragma once
#include "core/instruction_set.hpp"

namespace demdfn::bench {

// Triad a[k] = b[k] + s * c[k] over three arrays far larger than the caches, on `threads`
// OpenMP threads: the best of several passes, in GB/s counted as STREAM does (24 bytes per
// element: two reads and a write, the write's line fill not counted).
double triad_gb_per_s(int threads);

// Independent multiplications and additions (no fused multiply-add, as the kernels) on the
// registers of `set` (2, 4 or 8 doubles), on `threads` threads: GFLOP/s.
double peak_gflop_per_s(InstructionSet set, int threads);

}  // namespace demdfn::bench
