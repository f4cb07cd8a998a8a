// Critical time step of the explicit scheme: dt_crit = min_i sqrt(m_i / k_i), with k_i the
// sum of the translational stiffnesses acting on disk i (and the same for rotation with
// I_i and the rotational stiffnesses). The step used is safety * dt_crit.
#pragma once
#include <cstddef>

#include "solver/model.hpp"

namespace demdfn {

struct CriticalStep {
  double time_step = 0.0;    // s
  std::size_t particle = 0;  // the disk that sets it
  bool rotational = false;   // set by rotation rather than translation
};

// Uses intact bonds, the contact candidates of the current lists (whether touching or not,
// since they may touch later) and wall candidates; a disk with none of these is given the
// stiffness of two contacts of its own size, so the estimate stays valid once it touches.
CriticalStep critical_time_step(const Model& model);

// Scales masses and inertias so that safety * dt_crit equals `target`; returns the largest
// mass scaling factor applied (1 when no disk needed scaling).
double apply_density_scaling(Model& model, double target, double safety);

}  // namespace demdfn
