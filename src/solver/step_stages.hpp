// The stages of Model::step (ARCHITECTURE.md, "One time step") and the wall time spent in
// each, summed over the steps a model takes while its stage clock runs (Model::time_stages).
// The benchmarks' per-stage table (bench/roofline.cpp) and the profile line of a run's log
// read it.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>

namespace demdfn {

enum class StepStage : std::uint8_t {
  rebuild,   // contact lists, when needed
  bonds,     // bond forces and failure
  cracks,    // crack events of the bonds that failed
  contacts,  // disk-disk contact forces
  walls,     // disk-wall contact forces and wall reactions
  gather,    // per-particle sums
  grips,     // grip reactions
  motion,    // damping and leapfrog update
  boundary,  // walls move, boundary work, clock
};
inline constexpr std::size_t kStepStages = 9;

const char* name_of(StepStage stage);

struct StageTimes {
  std::array<double, kStepStages> seconds{};  // by StepStage
  std::uint64_t steps = 0;                    // steps timed

  double& operator[](StepStage s) { return seconds[static_cast<std::size_t>(s)]; }
  double operator[](StepStage s) const { return seconds[static_cast<std::size_t>(s)]; }
  double total() const;
};

}  // namespace demdfn
