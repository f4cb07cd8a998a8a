#include "solver/guard.hpp"

#include <fmt/core.h>

#include <cmath>

#include "core/error.hpp"

namespace demdfn {

namespace {

constexpr const char* kTimeStepHint =
    "likely cause: the time step is too large for the stiffnesses (lower solver.safety or "
    "solver.time_step, or check the stiffness and density values)";

bool finite_particle(const ParticleStore& P, std::size_t p) {
  return std::isfinite(P.x[p]) && std::isfinite(P.y[p]) && std::isfinite(P.vx[p]) &&
         std::isfinite(P.vy[p]) && std::isfinite(P.omega[p]) && std::isfinite(P.fx[p]) &&
         std::isfinite(P.fy[p]) && std::isfinite(P.torque[p]);
}

}  // namespace

void DivergenceGuard::check(const Model& m) {
  const auto& P = m.particles;
  if (!std::isfinite(m.last_max_step_ratio()) || m.last_max_step_ratio() > 0.5) {
    // Find the culprit: the first non-finite disk, else the fastest relative to its size.
    std::size_t worst = 0;
    double worst_ratio = -1.0;
    for (std::size_t p = 0; p < P.size(); ++p) {
      if (!finite_particle(P, p))
        throw Error(
            fmt::format("diverged at step {}: particle {} has a non-finite position, "
                        "velocity or force; {}",
                        m.step_count, p, kTimeStepHint));
      const double ratio = std::hypot(P.vx[p], P.vy[p]) * m.time_step / P.radius[p];
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst = p;
      }
    }
    throw Error(
        fmt::format("diverged at step {}: particle {} moved {:.3g} of its radius in one "
                    "step (limit 0.5); {}",
                    m.step_count, worst, worst_ratio, kTimeStepHint));
  }
  // Energy balance: mechanical energy may not exceed what was there plus the work put in.
  const EnergyLedger e = m.energy();
  if (!has_reference_) {
    has_reference_ = true;
    reference_energy_ = e.total_mechanical();
    reference_work_ = e.boundary_work;
  }
  const double available = reference_energy_ + std::max(0.0, e.boundary_work - reference_work_);
  const double excess = e.total_mechanical() - 2.0 * available;
  const double floor = 1e-12 * std::max(1.0, m.particles.total_mass());
  if (excess > floor && excess > 2.0 * previous_excess_ && previous_excess_ > floor) {
    // Name the disk with the largest kinetic energy: where the instability grows.
    std::size_t worst = 0;
    double worst_ke = -1.0;
    for (std::size_t p = 0; p < P.size(); ++p) {
      const double ke = P.mass[p] * (P.vx[p] * P.vx[p] + P.vy[p] * P.vy[p]);
      if (ke > worst_ke) {
        worst_ke = ke;
        worst = p;
      }
    }
    throw Error(
        fmt::format("diverged at step {}: mechanical energy {:.4g} J exceeds twice the "
                    "initial energy plus boundary work ({:.4g} J) and keeps growing; "
                    "fastest particle {}; {}",
                    m.step_count, e.total_mechanical(), available, worst, kTimeStepHint));
  }
  previous_excess_ = excess;
}

}  // namespace demdfn
