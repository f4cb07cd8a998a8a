// The AVX-512 path of the step's kernels, compiled with -march=x86-64-v4: the bond and contact
// loops in blocks of 8 pairs and the motion loop in blocks of 8 disks
// (vector_traits_avx512.hpp), and the AVX2 gather in intrinsics. Same bits as the portable
// path (tests/test_kernel_paths.cpp).
#include "solver/kernels/bond_loop_blocks.hpp"
#include "solver/kernels/contact_loop_blocks.hpp"
#include "solver/kernels/gather_avx2.hpp"
#include "solver/kernels/motion_loop_blocks.hpp"
#include "solver/kernels/step_kernels.hpp"
#include "solver/kernels/step_loops.hpp"
#include "solver/kernels/vector_traits_avx512.hpp"

namespace demdfn::avx512 {

std::uint64_t bond_kernel(const BondKernel& K, std::size_t begin, std::size_t end) {
  return bond_kernel_of<Avx512Lanes>(K, begin, end);
}

void contact_kernel(const ContactKernel& K, std::size_t begin, std::size_t end,
                    bool smooth_joints) {
  contact_kernel_of<Avx512Lanes>(K, begin, end, smooth_joints);
}

void gather_kernel(const GatherKernel& K, std::size_t begin, std::size_t end) {
  gather_avx2(K, begin, end);
}

MotionMaxima motion_kernel(const MotionKernel& K, std::size_t begin, std::size_t end) {
  return motion_kernel_of<Avx512Lanes>(K, begin, end);
}

}  // namespace demdfn::avx512
