#include "solver/model_builder.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "bonds/bond_builder.hpp"
#include "core/error.hpp"
#include "particles/packing.hpp"
#include "solver/time_step.hpp"

namespace demdfn {

ContactStiffness contact_stiffness_from(const StiffnessInput& input) {
  ContactStiffness s;
  if (input.modulus) {
    s.by_modulus = true;
    s.modulus = *input.modulus;
    s.ratio = input.stiffness_ratio.value_or(2.5);
  } else if (input.normal && input.shear) {
    s.by_modulus = false;
    s.normal = *input.normal;
    s.shear = *input.shear;
  }
  return s;
}

JointLaw joint_law_from(const JointConfig& joint) {
  JointLaw law;
  law.kind =
      joint.law == JointConfig::Law::smooth ? JointLaw::Kind::smooth : JointLaw::Kind::frictional;
  if (joint.normal_stiffness && joint.shear_stiffness) {
    law.normal_stiffness = *joint.normal_stiffness;
    law.shear_stiffness = *joint.shear_stiffness;
  }
  law.tan_dilation =
      joint.dilation_deg == 0.0 ? 0.0 : std::tan(joint.dilation_deg * std::numbers::pi / 180.0);
  return law;
}

void apply_grips(Model& model, const std::vector<GripConfig>& grips) {
  auto& P = model.particles;
  for (std::size_t g = 0; g < grips.size(); ++g) {
    const GripConfig& c = grips[g];
    Grip grip;
    grip.name = c.name;
    grip.vx = c.velocity.x;
    grip.vy = c.velocity.y;
    std::size_t members = 0;
    for (std::size_t p = 0; p < P.size(); ++p) {
      if (P.fixed[p]) continue;  // a disk belongs to the first band that holds it
      if (P.y[p] < c.y_min || P.y[p] > c.y_max || P.x[p] < c.x_min || P.x[p] > c.x_max) continue;
      P.fixed[p] = c.lateral_free ? kFixY : kFixAll;
      P.group[p] = static_cast<std::int32_t>(g);
      if (!c.lateral_free) {
        P.vx[p] = c.velocity.x;
        P.omega[p] = 0.0;
      }
      P.vy[p] = c.velocity.y;
      ++members;
    }
    if (members == 0)
      throw Error(fmt::format("grip '{}': no particle centre lies in the band y in [{}, {}]",
                              c.name, c.y_min, c.y_max));
    model.grips.push_back(grip);
  }
}

Model build_model(const Config& config, BuildReport* report) {
  const Packing packing = make_packing(config.sample, config.packing);
  if (packing.size() == 0) throw Error("build: the packing holds no particle");
  Model m;
  m.thickness = config.sample.thickness;
  for (std::size_t k = 0; k < packing.size(); ++k)
    m.particles.add(packing.x[k], packing.y[k], packing.r[k], config.material.density, m.thickness);
  const double mean_r = m.mean_radius();
  m.damping = config.solver.damping;
  m.skin = config.solver.skin * mean_r;
  m.contact_stiffness = contact_stiffness_from(config.material.contact.stiffness);
  m.contact_friction = config.material.contact.friction;
  m.joint_friction = config.material.contact.friction;
  m.joint_law = joint_law_from(config.material.joint);
  create_bonds(m, config.material.bond, config.packing.bond_gap_tolerance * mean_r);
  for (const WallConfig& wc : config.walls) {
    Wall w;
    w.name = wc.name;
    w.p1 = wc.p1;
    w.p2 = wc.p2;
    w.velocity = wc.velocity;
    w.friction = wc.friction;
    m.walls.push_back(w);
  }
  apply_grips(m, config.grips);
  m.rebuild_contacts();

  BuildReport r;
  const CriticalStep crit = critical_time_step(m);
  r.critical_time_step = crit.time_step;
  r.critical_particle = crit.particle;
  r.critical_rotational = crit.rotational;
  if (config.solver.time_step) {
    r.automatic_time_step = false;
    m.time_step = *config.solver.time_step;
    if (config.solver.density_scaling)
      r.density_scaling_factor = apply_density_scaling(m, m.time_step, config.solver.safety);
  } else {
    m.time_step = config.solver.safety * crit.time_step;
  }
  if (report) *report = r;
  return m;
}

}  // namespace demdfn
