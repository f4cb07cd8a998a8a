// Everything build_model needs to make a ready-to-run Model: the sample and its packing, the
// material (bonds, contacts, joints), walls, grip bands and the solver's settings. Each part is
// the parameter struct of the stage that uses it; config/config.hpp adds what a run needs
// beyond the model (test, stages, measurements, outputs, fractures).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bonds/bond_params.hpp"
#include "contact/contact_params.hpp"
#include "core/vec2.hpp"
#include "particles/packing_params.hpp"

namespace demdfn {

struct MaterialParams {
  double density = 2650.0;  // kg/m^3
  ContactParams contact;
  BondParams bond;
  JointParams joint;

  bool operator==(const MaterialParams&) const = default;
};

// Particles whose centre lies in the band [y_min, y_max] (and x in [x_min, x_max]) move
// at a prescribed velocity: the grips of a direct tension test.
struct GripParams {
  std::string name;
  double x_min = -1e300, x_max = 1e300;
  double y_min = 0.0, y_max = 0.0;
  Vec2 velocity;
  bool lateral_free = false;  // true: only y is prescribed, the disks may move sideways and turn

  bool operator==(const GripParams&) const = default;
};

struct SolverParams {
  std::uint64_t steps = 1000;
  double damping = 0.7;                // local non-viscous damping alpha
  double safety = 0.8;                 // fraction of the critical time step
  std::optional<double> time_step;     // s; absent: automatic
  double skin = 0.1;                   // neighbour-list skin as a fraction of the mean radius
  int threads = 0;                     // 0: OpenMP default; at most kThreadBound
  std::optional<double> memory_limit;  // bytes; absent: core/resources' default
  bool density_scaling = false;        // scale masses so that the time step is `time_step`
  std::uint64_t guard_interval = 100;  // steps between divergence checks

  bool operator==(const SolverParams&) const = default;
};

struct ModelParams {
  SampleParams sample;
  PackingParams packing;
  MaterialParams material;
  std::vector<WallParams> walls;
  std::vector<GripParams> grips;
  SolverParams solver;

  bool operator==(const ModelParams&) const = default;
};

}  // namespace demdfn
