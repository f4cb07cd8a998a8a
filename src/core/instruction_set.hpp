// Which instruction set the step's kernels run on (solver/kernels/): portable C++ compiled for
// the build's baseline, AVX2 or AVX-512. One binary holds every path its processor family can
// have; the best one this processor runs is chosen once, at the first use. The environment
// variable DEMDFN_ISA (portable, avx2, avx512) or set_kernel_instruction_set forces a path,
// so that tests and benchmarks run each on one machine. Every path gives the same bits.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace demdfn {

enum class InstructionSet { portable, avx2, avx512 };

const char* name_of(InstructionSet set);
std::optional<InstructionSet> instruction_set_from_name(std::string_view name);
// portable, avx2, avx512: the sets the kernels are written for.
std::vector<InstructionSet> all_instruction_sets();

// Compiled into this binary (x86-64 builds have all three).
bool instruction_set_built(InstructionSet set);
// Built, and this processor (and its operating system) runs it.
bool instruction_set_runs_here(InstructionSet set);
// What the processor lacks for `set`, for messages: "AVX-512 (x86-64-v4: F, BW, CD, DQ, VL)".
std::string instruction_set_needs(InstructionSet set);

// The path the kernels take: DEMDFN_ISA when set (an unknown name, or a set this processor
// does not run, throws demdfn::Error naming the variable and the value), else the best set
// that runs here.
InstructionSet kernel_instruction_set();
// Forces a path; throws demdfn::Error when it does not run here.
void set_kernel_instruction_set(InstructionSet set);
// As set_kernel_instruction_set for a name given by the user through `source` (an option or
// variable named in the message).
void set_kernel_instruction_set(std::string_view name, std::string_view source);

}  // namespace demdfn
