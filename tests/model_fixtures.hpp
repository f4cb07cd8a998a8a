// Small models shared by the physics tests.
#pragma once
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "config/config.hpp"
#include "solver/model.hpp"
#include "solver/model_builder.hpp"

namespace demdfn::testing {

// A bonded rectangular sample with the given packing, no walls, no damping by default.
inline Config lattice_config(PackingParams::Kind kind, double width, double height, double radius) {
  Config c;
  c.sample.width = width;
  c.sample.height = height;
  c.packing.kind = kind;
  c.packing.radius = radius;
  c.material.bond.stiffness.modulus = 20e9;
  c.material.bond.stiffness.stiffness_ratio = 2.5;
  c.material.contact.stiffness.modulus = 20e9;
  c.material.contact.stiffness.stiffness_ratio = 2.5;
  c.solver.damping = 0.0;
  return c;
}

// Two disks of radius r at distance 2r along x, bonded, at rest.
inline Model two_bonded_disks(double r, double kn, double ks, double sigma_c, double cohesion) {
  Model m;
  m.particles.add(0.0, 0.0, r, 2650.0, 1.0);
  m.particles.add(2.0 * r, 0.0, r, 2650.0, 1.0);
  const double area = 2.0 * r, inertia = 2.0 * r * r * r / 3.0;
  m.bonds.add(0, 1, 2.0 * r, kn, ks, kn / area * inertia, area, r, inertia, sigma_c, cohesion);
  m.bonds.build_incidence(2);
  m.damping = 0.0;
  m.skin = 0.1 * r;
  m.time_step = 1e-9;
  return m;
}

// Every unbonded pair (a < b) closer than r_a + r_b + skin, by brute force: the contact
// list's candidates, in its order.
inline std::vector<std::pair<int, int>> unbonded_candidates(const Model& m) {
  std::set<std::pair<int, int>> bonded;
  for (std::size_t k = 0; k < m.bonds.size(); ++k)
    if (m.bonds.state[k] == BondState::intact) bonded.insert({m.bonds.i[k], m.bonds.j[k]});
  std::vector<std::pair<int, int>> brute;
  const auto& P = m.particles;
  for (int a = 0; a < static_cast<int>(P.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(P.size()); ++b)
      if (std::hypot(P.x[b] - P.x[a], P.y[b] - P.y[a]) < P.radius[a] + P.radius[b] + m.skin &&
          !bonded.count({a, b}))
        brute.emplace_back(a, b);
  return brute;
}

// The pairs of the model's contact list, in its order.
inline std::vector<std::pair<int, int>> listed_contacts(const Model& m) {
  std::vector<std::pair<int, int>> listed;
  for (std::size_t k = 0; k < m.contacts.size(); ++k)
    listed.emplace_back(m.contacts.i[k], m.contacts.j[k]);
  return listed;
}

// A [[dfn]] entry of one crack of `length` (m) at `dip` degrees, centred in the sample.
inline DfnSpec single_crack_entry(double length, double dip_deg) {
  DfnSpec s;
  s.kind = DfnSpec::Kind::single;
  s.single.length = length;
  s.single.dip_deg = dip_deg;
  return s;
}

}  // namespace demdfn::testing
