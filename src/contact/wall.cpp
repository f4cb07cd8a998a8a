#include "contact/wall.hpp"

#include <algorithm>

namespace demdfn {

Vec2 closest_point_on_segment(Vec2 p1, Vec2 p2, Vec2 q) {
  const Vec2 d = p2 - p1;
  const double len2 = dot(d, d);
  if (len2 <= 0.0) return p1;
  const double s = std::clamp(dot(q - p1, d) / len2, 0.0, 1.0);
  return p1 + s * d;
}

void WallContactList::clear() {
  wall.clear();
  particle.clear();
  kn.clear();
  ks.clear();
  friction.clear();
  fs.clear();
  fn.clear();
  slip_work.clear();
  force_x.clear();
  force_y.clear();
  torque.clear();
}

void WallContactList::push(std::int32_t w, std::int32_t p, double kn_pair, double ks_pair,
                           double mu) {
  wall.push_back(w);
  particle.push_back(p);
  kn.push_back(kn_pair);
  ks.push_back(ks_pair);
  friction.push_back(mu);
  fs.push_back(0.0);
  fn.push_back(0.0);
  slip_work.push_back(0.0);
  force_x.push_back(0.0);
  force_y.push_back(0.0);
  torque.push_back(0.0);
}

}  // namespace demdfn
