#include "core/instruction_set.hpp"

#include <fmt/core.h>

#include <atomic>
#include <cstdlib>

#include "core/error.hpp"

namespace demdfn {

namespace {

constexpr int kUndecided = -1;
std::atomic<int> active{kUndecided};

bool processor_runs(InstructionSet set) {
#if defined(__x86_64__) && defined(__GNUC__)
  // The kernels of each path are compiled with -march=x86-64-v3 (AVX2, FMA, BMI1/2, ...) or
  // x86-64-v4 (AVX-512 F, BW, CD, DQ, VL): ask for the whole level, as the compiler may use
  // any of it. (The check includes the operating system's support of the wide registers.)
  __builtin_cpu_init();
  switch (set) {
    case InstructionSet::portable:
      return true;
    case InstructionSet::avx2:
      return __builtin_cpu_supports("x86-64-v3") != 0;
    case InstructionSet::avx512:
      return __builtin_cpu_supports("x86-64-v4") != 0;
  }
  return false;
#else
  return set == InstructionSet::portable;
#endif
}

InstructionSet best_here() {
  for (InstructionSet s : {InstructionSet::avx512, InstructionSet::avx2})
    if (instruction_set_runs_here(s)) return s;
  return InstructionSet::portable;
}

std::string names_that_run_here() {
  std::string text;
  for (InstructionSet s : all_instruction_sets())
    if (instruction_set_runs_here(s))
      text += fmt::format("{}{}", text.empty() ? "" : ", ", name_of(s));
  return text;
}

}  // namespace

const char* name_of(InstructionSet set) {
  switch (set) {
    case InstructionSet::portable:
      return "portable";
    case InstructionSet::avx2:
      return "avx2";
    case InstructionSet::avx512:
      return "avx512";
  }
  return "?";
}

std::optional<InstructionSet> instruction_set_from_name(std::string_view name) {
  for (InstructionSet s : all_instruction_sets())
    if (name == name_of(s)) return s;
  return std::nullopt;
}

std::vector<InstructionSet> all_instruction_sets() {
  return {InstructionSet::portable, InstructionSet::avx2, InstructionSet::avx512};
}

bool instruction_set_built([[maybe_unused]] InstructionSet set) {
#ifdef DEMDFN_X86_KERNELS
  return true;
#else
  return set == InstructionSet::portable;
#endif
}

bool instruction_set_runs_here(InstructionSet set) {
  return instruction_set_built(set) && processor_runs(set);
}

std::string instruction_set_needs(InstructionSet set) {
  switch (set) {
    case InstructionSet::portable:
      return "nothing";
    case InstructionSet::avx2:
      return "AVX2 (x86-64-v3: AVX2, FMA, BMI1, BMI2, F16C, LZCNT, MOVBE)";
    case InstructionSet::avx512:
      return "AVX-512 (x86-64-v4: AVX-512 F, BW, CD, DQ, VL)";
  }
  return "?";
}

InstructionSet kernel_instruction_set() {
  const int set = active.load(std::memory_order_relaxed);
  if (set != kUndecided) return static_cast<InstructionSet>(set);
  const char* forced = std::getenv("DEMDFN_ISA");
  if (forced && *forced)
    set_kernel_instruction_set(forced, "DEMDFN_ISA");
  else
    active.store(static_cast<int>(best_here()), std::memory_order_relaxed);
  return static_cast<InstructionSet>(active.load(std::memory_order_relaxed));
}

void set_kernel_instruction_set(InstructionSet set) {
  if (!instruction_set_built(set))
    throw Error(fmt::format("instruction set {}: not compiled into this build (it has: {})",
                            name_of(set), names_that_run_here()));
  if (!processor_runs(set))
    throw Error(fmt::format("instruction set {}: this processor lacks {} (it runs: {})",
                            name_of(set), instruction_set_needs(set), names_that_run_here()));
  active.store(static_cast<int>(set), std::memory_order_relaxed);
}

void set_kernel_instruction_set(std::string_view name, std::string_view source) {
  const auto set = instruction_set_from_name(name);
  if (!set)
    throw Error(fmt::format("{} = '{}': unknown instruction set (one of: portable, avx2, avx512)",
                            source, name));
  try {
    set_kernel_instruction_set(*set);
  } catch (const Error& e) {
    throw Error(fmt::format("{} = '{}': {}", source, name, e.what()));
  }
}

}  // namespace demdfn
