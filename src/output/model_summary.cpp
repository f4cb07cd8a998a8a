#include "output/model_summary.hpp"

#include <fmt/format.h>

#include <cstdint>

#include "core/error.hpp"
#include "measure/contact_counting.hpp"
#include "solver/model.hpp"

namespace demdfn {

nlohmann::json model_summary(const Model& model) {
  using nlohmann::json;
  const ParticleStore& P = model.particles;
  const BondStore& B = model.bonds;

  std::uint64_t joint_particles = 0, fixed_particles = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    joint_particles += (P.type[p] == ParticleType::joint);
    fixed_particles += (P.fixed[p] != 0);
  }
  std::uint64_t by_state[4] = {0, 0, 0, 0};
  for (BondState s : B.state) {
    const auto k = static_cast<std::size_t>(s);
    if (k < 4) ++by_state[k];
  }
  std::uint64_t touching_regular = 0, touching_joint = 0;
  for (const TouchingPair& c : touching_pairs(model))
    (c.kind == ContactKind::joint ? touching_joint : touching_regular) += 1;
  const std::size_t touching_wall = touching_walls(model).size();

  std::uint64_t cracks_tension = 0, cracks_shear = 0;
  for (const CrackEvent& e : model.cracks) {
    cracks_tension += (e.mode == BondState::broken_tension);
    cracks_shear += (e.mode == BondState::broken_shear);
  }

  const EnergyLedger e = model.energy();
  json energy = {
      {"kinetic_j", e.kinetic},
      {"bond_strain_j", e.bond_strain},
      {"contact_strain_j", e.contact_strain},
      {"damping_dissipated_j", e.damping_dissipated},
      {"friction_dissipated_j", e.friction_dissipated},
      {"bond_break_released_j", e.bond_break_released},
      {"boundary_work_j", e.boundary_work},
      {"total_mechanical_j", e.total_mechanical()},
  };

  json walls = json::array();
  for (const Wall& w : model.walls)
    walls.push_back({{"name", w.name},
                     {"force_x_n", w.force.x},
                     {"force_y_n", w.force.y},
                     {"velocity_x_m_s", w.velocity.x},
                     {"velocity_y_m_s", w.velocity.y},
                     {"work_j", w.work_done}});
  json grips = json::array();
  for (const Grip& g : model.grips)
    grips.push_back({{"name", g.name},
                     {"force_x_n", g.force_x},
                     {"force_y_n", g.force_y},
                     {"velocity_x_m_s", g.vx},
                     {"velocity_y_m_s", g.vy},
                     {"work_j", g.work_done}});

  json s;
  s["particles"] = P.size();
  s["particles_joint"] = joint_particles;
  s["particles_fixed"] = fixed_particles;
  s["mean_radius_m"] = model.mean_radius();
  s["thickness_m"] = model.thickness;
  s["bonds"] = B.size();
  s["bonds_intact"] = by_state[static_cast<int>(BondState::intact)];
  s["bonds_broken_tension"] = by_state[static_cast<int>(BondState::broken_tension)];
  s["bonds_broken_shear"] = by_state[static_cast<int>(BondState::broken_shear)];
  s["bonds_removed"] = by_state[static_cast<int>(BondState::removed)];
  s["joint_pairs"] = model.joints.size();
  s["contacts_touching"] = touching_regular;
  s["contacts_touching_joint"] = touching_joint;
  s["wall_contacts_touching"] = touching_wall;
  s["contact_pairs_listed"] = model.contacts.size();
  s["time_step_s"] = model.time_step;
  s["steps"] = model.step_count;
  s["time_s"] = model.time;
  s["energy"] = std::move(energy);
  s["unbalanced_force_ratio"] = model.unbalanced_force_ratio();
  s["walls"] = std::move(walls);
  s["grips"] = std::move(grips);
  s["cracks"] = {
      {"total", model.cracks.size()}, {"tension", cracks_tension}, {"shear", cracks_shear}};
  return s;
}

}  // namespace demdfn
