// The stores of a model state as the measurements read them (measure/, inversion/): disks,
// bonds, contact lists with their last forces, walls, joint pairs and the thickness. A Model
// converts to it (solver/model.hpp), so that code below the solver can read a state without
// knowing the Model. It refers to the stores; they must outlive it.
#pragma once
#include <cstdint>
#include <span>

#include "bonds/bond_store.hpp"
#include "contact/contact_list.hpp"
#include "contact/wall.hpp"
#include "particles/particle_store.hpp"

namespace demdfn {

struct StateView {
  const ParticleStore& particles;
  const BondStore& bonds;
  const ContactList& contacts;
  const WallContactList& wall_contacts;
  std::span<const Wall> walls;
  std::span<const std::uint64_t> joint_pairs;  // keys (core/pair_key.hpp), sorted
  double thickness = 1.0;                      // m

  double mean_radius() const { return demdfn::mean_radius(particles); }
};

}  // namespace demdfn
