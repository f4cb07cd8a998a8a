#include "solver/model_builder.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "bonds/bond_builder.hpp"
#include "core/error.hpp"
#include "solver/model_estimate.hpp"
#include "solver/relaxed_packing.hpp"
#include "solver/time_step.hpp"

namespace demdfn {

void apply_grips(Model& model, const std::vector<GripParams>& grips) {
  auto& P = model.particles;
  for (std::size_t g = 0; g < grips.size(); ++g) {
    const GripParams& c = grips[g];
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

namespace {

// The critical step of the model as it stands, into the report.
void record_critical_step(const Model& m, BuildReport& r) {
  const CriticalStep crit = critical_time_step(m);
  r.critical_time_step = crit.time_step;
  r.critical_particle = crit.particle;
  r.critical_rotational = crit.rotational;
}

}  // namespace

Model build_model(const ModelParams& config, BuildReport* report, const BuildSteps& steps) {
  require_model_fits(estimate_model(config), config, "");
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
  m.joint_friction = config.material.joint.friction;
  m.joint_law = joint_law_from(config.material.joint);
  m.bonds = create_bonds(m.particles, config.material.bond,
                         config.packing.bond_gap_tolerance * mean_r, m.thickness);
  for (const WallParams& wc : config.walls) {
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
  record_critical_step(m, r);
  if (config.solver.time_step) {
    r.automatic_time_step = false;
    m.time_step = *config.solver.time_step;
    if (config.solver.density_scaling)
      r.density_scaling_factor = apply_density_scaling(m, m.time_step, config.solver.safety);
  } else {
    m.time_step = config.solver.safety * r.critical_time_step;
  }
  if (steps.insert) steps.insert(m);
  if (steps.boundary) {
    steps.boundary(m);
    // The platens' contacts stiffen the disks they touch: the step is found again with them.
    m.rebuild_contacts();
    if (r.automatic_time_step) {
      record_critical_step(m, r);
      m.time_step = config.solver.safety * r.critical_time_step;
    }
  }
  if (report) *report = r;
  return m;
}

}  // namespace demdfn
