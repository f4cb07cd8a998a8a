// Particle store: one array per field (structure of arrays), hot fields first.
// Rigid disks of radius r and thickness t: m = rho*pi*r^2*t, I = m*r^2/2.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/column.hpp"

namespace demdfn {

// Prescribed-velocity flags of ParticleStore::fixed (bit mask): a grip band holds its disks
// velocity in y, and in x and rotation too unless its lateral motion is free.
inline constexpr std::uint8_t kFixX = 1, kFixY = 2, kFixRotation = 4;
inline constexpr std::uint8_t kFixAll = kFixX | kFixY | kFixRotation;

// Type I: regular particle; type II: joint particle (a link of it was removed by a fracture).
enum class ParticleType : std::uint8_t { regular = 1, joint = 2 };

struct ParticleStore {
  // hot: state and forces, touched every step
  Column<double> x, y, theta;
  Column<double> vx, vy, omega;
  Column<double> fx, fy, torque;
  Column<double> radius, inv_mass, inv_inertia;
  // cold: bookkeeping
  Column<double> mass, inertia;
  Column<std::uint8_t> fixed;  // kFix* bits: velocity prescribed, forces do not change it
  Column<ParticleType> type;
  Column<std::int32_t> group;  // user group id (grip band index, ...), -1 none

  std::size_t size() const { return x.size(); }

  // Adds a disk at rest; returns its index.
  std::size_t add(double px, double py, double r, double density, double thickness);
  void clear_forces();
  // Total mass, for diagnostics.
  double total_mass() const;
};

// Mean disk radius, summed in index order (0 for no disk).
double mean_radius(const ParticleStore& particles);

}  // namespace demdfn
