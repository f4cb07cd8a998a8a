// Rigid straight walls (platens) with a prescribed velocity, and the list of disk-wall
// contacts with their shear history. The force each wall receives from the disks is
// summed every step in a fixed order.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/incidence.hpp"
#include "core/vec2.hpp"

namespace demdfn {

struct Wall {
  std::string name;
  Vec2 p1, p2;    // current end points
  Vec2 velocity;  // prescribed, m/s
  double friction = 0.0;
  Vec2 force;  // force exerted by the disks on the wall this step, N
  Vec2 moved_since_rebuild;
  double work_done = 0.0;  // work done by the wall on the disks, J
};

// Closest point of segment p1-p2 to q.
Vec2 closest_point_on_segment(Vec2 p1, Vec2 p2, Vec2 q);

struct WallContactList {
  std::vector<std::int32_t> wall, particle;
  std::vector<double> kn, ks, friction;
  std::vector<double> fs, fn, slip_work;
  std::vector<double> force_x, force_y, torque;  // on the particle
  Incidence incidence;                           // particle -> wall contacts (one-sided)

  std::size_t size() const { return particle.size(); }
  void clear();
  void push(std::int32_t w, std::int32_t p, double kn_pair, double ks_pair, double mu);
};

}  // namespace demdfn
