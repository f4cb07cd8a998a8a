// Small models shared by the physics tests.
#pragma once
#include <cmath>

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

// A [[dfn]] entry of one crack of `length` (m) at `dip` degrees, centred in the sample.
inline DfnSpec single_crack_entry(double length, double dip_deg) {
  DfnSpec s;
  s.kind = DfnSpec::Kind::single;
  s.single.length = length;
  s.single.dip_deg = dip_deg;
  return s;
}

}  // namespace demdfn::testing
