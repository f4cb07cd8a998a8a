// The models the step benchmarks run (bench_step.cpp, roofline.cpp): the paper model (100 mm x
// 100 mm, R = 0.5 mm, hexagonal, about 11,400 bonded disks) and about 10^6 disks (1 m x 1 m),
// bonded, or with every bond broken and each neighbour pair an unbonded frictional contact in
// light compression (the contact law and its shear history, as LAMMPS' gran/hooke/history).
#pragma once
#include <map>
#include <memory>
#include <tuple>
#include <utility>

#include "config/config.hpp"
#include "solver/model.hpp"
#include "solver/model_builder.hpp"

namespace demdfn::bench {

inline Config sample_config(double side) {
  Config c;
  c.sample.width = side;
  c.sample.height = side;
  c.packing.radius = 0.5e-3;
  c.solver.damping = 0.7;
  return c;
}

// Built once per (side, variant, packing); runs copy it.
inline const Model& built_once(double side, bool contacts, PackingParams::Kind kind) {
  static std::map<std::tuple<double, bool, PackingParams::Kind>, std::unique_ptr<Model>> cache;
  auto& slot = cache[{side, contacts, kind}];
  if (slot) return *slot;
  Config c = sample_config(side);
  c.packing.kind = kind;
  slot = std::make_unique<Model>(build_model(c));
  if (contacts) {
    for (auto& s : slot->bonds.state) s = BondState::broken_tension;
    // Shrink the lattice by 0.001 % so that every neighbour pair overlaps slightly (the
    // sample stays near equilibrium: no rebuilds while it is timed).
    for (std::size_t p = 0; p < slot->particles.size(); ++p) {
      slot->particles.x[p] *= 0.99999;
      slot->particles.y[p] *= 0.99999;
    }
    slot->rebuild_contacts();
  }
  return *slot;
}

// The hexagonal lattice of a square sample of `side` m, bonded or with contacts.
inline const Model& prototype(double side, bool contacts) {
  return built_once(side, contacts, PackingParams::Kind::hexagonal);
}

// A bonded polydisperse packing (the packing's default radius ratio, mean radius 0.5 mm) of a
// square sample of `side` m: its disks are numbered in no spatial order, so most bond blocks
// read their far ends with gathers (solver/kernels/pair_block_windows.hpp).
inline const Model& polydisperse_prototype(double side) {
  return built_once(side, false, PackingParams::Kind::polydisperse);
}

inline constexpr double kPaperSide = 0.1;    // m
inline constexpr double kMillionSide = 1.0;  // m

}  // namespace demdfn::bench
