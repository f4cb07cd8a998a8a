#include "solver/model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include "bonds/parallel_bond_law.hpp"
#include "contact/linear_contact_law.hpp"
#include "core/balanced_ranges.hpp"
#include "core/cell_grid.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/instruction_set.hpp"
#include "core/pair_key.hpp"
#include "core/parallel.hpp"
#include "core/uniform_array.hpp"
#include "solver/kernels/step_kernels.hpp"

namespace demdfn {

std::uint64_t Model::pair_key(std::int32_t a, std::int32_t b) {
  return demdfn::pair_key(a, b);
}

bool Model::is_joint_pair(std::int32_t a, std::int32_t b) const {
  return joints.contains(pair_key(a, b));
}

JointPlane Model::joint_plane_of(std::size_t index, std::int32_t a, std::int32_t b,
                                 double touch) const {
  if (joints.plane(index).recorded()) return joints.plane(index);
  const std::int32_t lo = std::min(a, b), hi = std::max(a, b);
  const double dx = particles.x[hi] - particles.x[lo], dy = particles.y[hi] - particles.y[lo];
  const double d = std::sqrt(dx * dx + dy * dy);
  if (!(d > 0.0)) return {1.0, 0.0, touch};
  return {dx / d, dy / d, touch};
}

namespace {

// Carries the history (shear force, normal force, slip work; for disk contacts also the
// joint plane and the dilation) of the pairs present in both the old and the fresh list, both
// sorted by `key`; the slip work of the pairs that left is added to `retired`.
template <class List, class Key>
void carry_history(const List& old, List& fresh, Key key, double& retired) {
  std::size_t o = 0;
  for (std::size_t k = 0; k < fresh.size(); ++k) {
    const std::uint64_t wanted = key(fresh, k);
    while (o < old.size() && key(old, o) < wanted) retired += old.slip_work[o++];
    if (o < old.size() && key(old, o) == wanted) {
      fresh.fs[k] = old.fs[o];
      fresh.fn[k] = old.fn[o];
      fresh.slip_work[k] = old.slip_work[o];
      if constexpr (requires { fresh.dilation; }) {
        // Only a smooth-joint frame (a pair that was a regular contact before a fracture made
        // it joint keeps the plane just given to it).
        if (old.joint_nx[o] != 0.0 || old.joint_ny[o] != 0.0) {
          fresh.joint_nx[k] = old.joint_nx[o];
          fresh.joint_ny[k] = old.joint_ny[o];
          fresh.joint_touch[k] = old.joint_touch[o];
          fresh.dilation[k] = old.dilation[o];
        } else if (fresh.joint_nx[k] != 0.0 || fresh.joint_ny[k] != 0.0) {
          fresh.fs[k] = 0.0;  // the old shear force was along another direction
        }
      }
      ++o;
    }
  }
  for (; o < old.size(); ++o) retired += old.slip_work[o];
}

}  // namespace

std::int64_t Model::bond_between(std::int32_t a, std::int32_t b) const {
  return bonds.bond_between(a, b);
}

double Model::touch_distance(std::int32_t a, std::int32_t b, std::int64_t bond) const {
  return bonds.touch_distance(particles.radius[a] + particles.radius[b], bond);
}

void Model::set_disk(std::size_t k, double r, double m) {
  particles.radius[k] = r;
  particles.mass[k] = m;
  particles.inertia[k] = 0.5 * particles.mass[k] * r * r;
  particles.inv_mass[k] = 1.0 / particles.mass[k];
  particles.inv_inertia[k] = 1.0 / particles.inertia[k];
  request_rebuild();
}

std::size_t Model::add_joint_pairs(std::span<const std::int64_t> removed,
                                   std::vector<std::uint64_t> keys) {
  for (const std::int64_t b : removed) {
    bonds.state[b] = BondState::removed;
    bonds.force[b] = PairForce{};  // the force stage no longer writes its slot
  }
  if (!keys.empty() || !removed.empty()) request_rebuild();  // the pairs' contacts are joints
  return joints.add(std::move(keys));
}

double Model::mean_radius() const {
  return demdfn::mean_radius(particles);
}

void Model::rebuild_contacts() {
  const std::size_t n = particles.size();
  if (bonds.incidence.offsets.size() != n + 1) bonds.build_incidence(n);
  double rmax = 0.0;
  for (double r : particles.radius) rmax = std::max(rmax, r);

  // Disk-disk candidates: every pair within r_i + r_j + skin that has no intact bond.
  ContactList fresh;
  if (n > 0) {
    CellGrid grid;
    grid.build(particles.x, particles.y, 2.0 * rmax + skin);
    const auto& r = particles.radius;
    // bond_between(a, b), with disk a's bonds listed once for all its candidate pairs (pairs
    // come grouped by a): in a bonded sample every candidate is bonded, and the search is
    // most of a rebuild.
    std::int64_t listed = -1;
    std::vector<std::pair<std::int32_t, std::int64_t>> ends;  // other end, bond
    auto bond_of_pair = [&](std::int32_t a, std::int32_t b) -> std::int64_t {
      if (a != listed) {
        ends.clear();
        const auto& inc = bonds.incidence;
        for (std::uint32_t e = inc.offsets[a]; e < inc.offsets[a + 1]; ++e) {
          const std::uint32_t k = inc.entries[e] >> 1;
          ends.emplace_back(bonds.i[k] == a ? bonds.j[k] : bonds.i[k], k);
        }
        listed = a;
      }
      for (const auto& [other, k] : ends)
        if (other == b) return k;
      return -1;
    };
    grid.for_each_pair(
        particles.x, particles.y, [&](std::size_t a, std::size_t b) { return r[a] + r[b] + skin; },
        [&](std::size_t a, std::size_t b) {
          const auto ia = static_cast<std::int32_t>(a), ib = static_cast<std::int32_t>(b);
          const std::int64_t bond = bond_of_pair(ia, ib);
          if (bond >= 0 && bonds.state[bond] == BondState::intact) return;
          const std::optional<std::size_t> joint = joints.find(pair_key(ia, ib));
          double kn = contact_stiffness.kn(r[a], r[b], thickness);
          double ks = contact_stiffness.ks_from(kn);
          const double touch = touch_distance(ia, ib, bond);
          if (!joint) {
            fresh.push(ia, ib, ContactKind::regular, kn, ks, contact_friction, touch);
            return;
          }
          if (joint_law.normal_stiffness > 0.0) {
            kn = joint_law.normal_stiffness;
            ks = joint_law.shear_stiffness;
          }
          JointPlane plane;
          if (joint_law.kind == JointLaw::Kind::smooth)
            plane = joint_plane_of(*joint, ia, ib, touch);
          fresh.push(ia, ib, ContactKind::joint, kn, ks, joint_friction, touch, plane);
        });
  }
  // Carry the shear history of pairs present in both lists (both sorted by (i, j)).
  carry_history(
      contacts, fresh, [](const ContactList& l, std::size_t k) { return pair_key(l.i[k], l.j[k]); },
      friction_work_retired);
  contacts = std::move(fresh);
  contacts.incidence.build(n, contacts.i, contacts.j);

  // Disk-wall candidates, with history carried the same way (sorted by (wall, particle)).
  WallContactList fresh_walls;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    for (std::size_t p = 0; p < n; ++p) {
      const Vec2 q{particles.x[p], particles.y[p]};
      const double d = norm(q - closest_point_on_segment(wall.p1, wall.p2, q));
      if (d < particles.radius[p] + skin) {
        const double kn = contact_stiffness.kn_wall(particles.radius[p], thickness);
        fresh_walls.push(static_cast<std::int32_t>(w), static_cast<std::int32_t>(p), kn,
                         contact_stiffness.ks_from(kn), wall.friction);
      }
    }
  }
  carry_history(
      wall_contacts, fresh_walls,
      [](const WallContactList& l, std::size_t k) {
        return (static_cast<std::uint64_t>(l.wall[k]) << 32) |
               static_cast<std::uint64_t>(l.particle[k]);
      },
      friction_work_retired);
  wall_contacts = std::move(fresh_walls);
  std::vector<std::int32_t> none(wall_contacts.size(), -1);
  wall_contacts.incidence.build(n, wall_contacts.particle, none);

  x_ref_ = particles.x;
  y_ref_ = particles.y;
  for (Wall& w : walls) w.moved_since_rebuild = {};
  walls_listed_ = walls.size();
  max_displacement_ = 0.0;
  rebuild_needed_ = false;
  ++rebuild_count_;
  masks_.contacts_valid = false;  // the bonds' and disks' constants are as they were
}

const Model::ConstantMasks& Model::constant_masks() {
  if (!masks_.valid) {
    masks_.rest = uniform_mask(bonds.rest_length);
    masks_.kn = uniform_mask(bonds.kn);
    masks_.ks = uniform_mask(bonds.ks);
    masks_.kb = uniform_mask(bonds.kb);
    masks_.tension = uniform_mask(bonds.tension_limit);
    masks_.moment_factor = uniform_mask(bonds.moment_factor);
    masks_.shear = uniform_mask(bonds.shear_limit);
    masks_.radius = uniform_mask(particles.radius);
    masks_.inv_mass = uniform_mask(particles.inv_mass);
    masks_.inv_inertia = uniform_mask(particles.inv_inertia);
    masks_.grip_disks.clear();
    for (std::size_t p = 0; p < particles.size(); ++p) {
      const std::int32_t g = particles.group[p];
      if (particles.fixed[p] && g >= 0 && g < static_cast<std::int32_t>(grips.size()))
        masks_.grip_disks.push_back(static_cast<std::uint32_t>(p));
    }
    masks_.grips = grips.size();
    masks_.valid = true;
    masks_.contacts_valid = false;
  }
  if (!masks_.contacts_valid) {  // what a rebuild changes
    masks_.any_intact_bond = bonds.intact_count() > 0;
    masks_.contact_kn = uniform_mask(contacts.kn);
    masks_.contact_ks = uniform_mask(contacts.ks);
    masks_.friction = uniform_mask(contacts.friction);
    masks_.touch = uniform_mask(contacts.touch_distance);
    masks_.contacts_valid = true;
  }
  return masks_;
}

DiskMotion Model::disk_motion() const {
  return DiskMotion{particles.x.data(),     particles.y.data(),
                    particles.vx.data(),    particles.vy.data(),
                    particles.omega.data(), static_cast<std::int32_t>(particles.size())};
}

const PairBlockTable* Model::bond_block_table() {
  const int lanes = pair_block_lanes(kernel_instruction_set());
  const std::size_t disks = particles.size();
  if (!reads_block_table(lanes, disks)) return nullptr;
  if (bond_blocks_.lanes != lanes || bond_blocks_.disks != static_cast<std::int32_t>(disks) ||
      bond_blocks_.ends_version != bonds.ends_version() ||
      bond_blocks_.blocks.size() != bonds.size() / static_cast<std::size_t>(lanes)) {
    bond_blocks_ = pair_block_table(bonds.i.data(), bonds.j.data(), bonds.size(),
                                    static_cast<std::int32_t>(disks), lanes);
    bond_blocks_.ends_version = bonds.ends_version();
  }
  return &bond_blocks_;
}

BondKernel Model::bond_kernel_arguments() {
  const ConstantMasks& mask = constant_masks();
  return BondKernel{disk_motion(),
                    {particles.radius.data(), mask.radius},
                    bonds.i.data(),
                    bonds.j.data(),
                    {bonds.rest_length.data(), mask.rest},
                    {bonds.kn.data(), mask.kn},
                    {bonds.ks.data(), mask.ks},
                    {bonds.kb.data(), mask.kb},
                    {bonds.tension_limit.data(), mask.tension},
                    {bonds.moment_factor.data(), mask.moment_factor},
                    {bonds.shear_limit.data(), mask.shear},
                    time_step,
                    bonds.tan_friction,
                    bonds.fn.data(),
                    bonds.fs.data(),
                    bonds.moment.data(),
                    bonds.state.data(),
                    bonds.force.data(),
                    stream_pair_forces(particles.size()),
                    bond_block_table()};
}

void Model::bond_forces() {
  broken_this_step_ = 0;
  if (!constant_masks().any_intact_bond) return;
  const BondKernel kernel = bond_kernel_arguments();
  const InstructionSet set = kernel_instruction_set();
  for (const std::uint64_t b :
       for_balanced_ranges<std::uint64_t>(bonds.size(), [&](std::size_t begin, std::size_t end) {
         return bond_kernel(kernel, begin, end, set);
       }))
    broken_this_step_ += b;
}

void Model::record_breaks() {
  if (broken_this_step_ == 0) return;
  // Bonds that broke this step still hold their final forces; states are final.
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const BondState s = bonds.state[k];
    if (s == BondState::intact || s == BondState::removed) continue;
    if (bonds.fn[k] == 0.0 && bonds.fs[k] == 0.0 && bonds.moment[k] == 0.0) continue;
    const std::int32_t a = bonds.i[k], b = bonds.j[k];
    const double ra = particles.radius[a], rb = particles.radius[b];
    const double dx = particles.x[b] - particles.x[a], dy = particles.y[b] - particles.y[a];
    const double d = std::sqrt(dx * dx + dy * dy);
    const double s_mid = (ra + 0.5 * (d - ra - rb)) / d;
    CrackEvent e;
    e.step = step_count;
    e.time = time;
    e.x = particles.x[a] + s_mid * dx;
    e.y = particles.y[a] + s_mid * dy;
    e.bond = static_cast<std::uint32_t>(k);
    e.mode = s;
    cracks.push_back(e);
    bond_break_energy += bonds.fn[k] * bonds.fn[k] / (2.0 * bonds.kn[k]) +
                         bonds.fs[k] * bonds.fs[k] / (2.0 * bonds.ks[k]) +
                         bonds.moment[k] * bonds.moment[k] / (2.0 * bonds.kb[k]);
    bonds.fn[k] = bonds.fs[k] = bonds.moment[k] = 0.0;
  }
  rebuild_needed_ = true;  // the broken pairs become contact candidates
}

ContactKernel Model::contact_kernel_arguments() {
  const ConstantMasks& mask = constant_masks();
  return ContactKernel{disk_motion(),
                       particles.radius.data(),
                       &contacts,
                       {contacts.kn.data(), mask.contact_kn},
                       {contacts.ks.data(), mask.contact_ks},
                       {contacts.friction.data(), mask.friction},
                       {contacts.touch_distance.data(), mask.touch},
                       time_step,
                       joint_law.tan_dilation,
                       contacts.force.data(),
                       stream_pair_forces(particles.size())};
}

void Model::disk_contact_forces() {
  const ContactKernel kernel = contact_kernel_arguments();
  const bool smooth = joint_law.kind == JointLaw::Kind::smooth;
  const InstructionSet set = kernel_instruction_set();
  for_each_balanced_range(contacts.size(), [&](std::size_t begin, std::size_t end, std::size_t) {
    contact_kernel(kernel, begin, end, smooth, set);
  });
}

void Model::wall_contact_forces() {
  const std::size_t m = wall_contacts.size();
  const double dt = time_step;
  for (std::size_t k = 0; k < m; ++k) {
    const Wall& w = walls[wall_contacts.wall[k]];
    const std::int32_t p = wall_contacts.particle[k];
    const Vec2 q{particles.x[p], particles.y[p]};
    const Vec2 c = closest_point_on_segment(w.p1, w.p2, q);
    const Vec2 to_wall = c - q;
    const double d = norm(to_wall);
    const double overlap = particles.radius[p] - d;
    if (overlap <= 0.0 || d <= 0.0) {
      wall_contacts.fn[k] = wall_contacts.fs[k] = 0.0;
      wall_contacts.force_x[k] = wall_contacts.force_y[k] = wall_contacts.torque[k] = 0.0;
      continue;
    }
    const double nx = to_wall.x / d, ny = to_wall.y / d;  // particle -> wall
    const double tx = -ny, ty = nx;
    const double vcx = particles.vx[p] - particles.omega[p] * d * ny;
    const double vcy = particles.vy[p] + particles.omega[p] * d * nx;
    const double dus = ((w.velocity.x - vcx) * tx + (w.velocity.y - vcy) * ty) * dt;
    const LinearContactResult res =
        linear_contact(overlap, wall_contacts.kn[k], wall_contacts.ks[k], wall_contacts.friction[k],
                       wall_contacts.fs[k], dus);
    wall_contacts.fn[k] = res.fn;
    wall_contacts.fs[k] = res.fs;
    wall_contacts.slip_work[k] += res.slip_work;
    wall_contacts.force_x[k] = -res.fn * nx + res.fs * tx;
    wall_contacts.force_y[k] = -res.fn * ny + res.fs * ty;
    wall_contacts.torque[k] = d * res.fs;
  }
  // Reaction on each wall, summed in list order.
  for (Wall& w : walls) w.force = {};
  for (std::size_t k = 0; k < m; ++k) {
    Wall& w = walls[wall_contacts.wall[k]];
    w.force.x -= wall_contacts.force_x[k];
    w.force.y -= wall_contacts.force_y[k];
  }
}

GatherKernel Model::gather_kernel_arguments() {
  return GatherKernel{constant_masks().any_intact_bond ? &bonds.incidence : nullptr,
                      bonds.force.data(),
                      contacts.size() > 0 ? &contacts.incidence : nullptr,
                      contacts.force.data(),
                      wall_contacts.size() > 0 ? &wall_contacts.incidence : nullptr,
                      wall_contacts.force_x.data(),
                      wall_contacts.force_y.data(),
                      wall_contacts.torque.data(),
                      particles.fx.data(),
                      particles.fy.data(),
                      particles.torque.data()};
}

void Model::gather_forces() {
  const GatherKernel kernel = gather_kernel_arguments();
  const InstructionSet set = kernel_instruction_set();
  for_each_balanced_range(particles.size(), [&](std::size_t begin, std::size_t end, std::size_t) {
    gather_kernel(kernel, begin, end, set);
  });
}

void Model::grip_reactions() {
  for (Grip& g : grips) g.force_x = g.force_y = 0.0;
  if (grips.empty()) return;
  if (constant_masks().grips != grips.size()) masks_.valid = false;  // grips added since
  for (const std::uint32_t p : constant_masks().grip_disks) {
    // The grip holds its disks against the force the rest of the sample exerts on them.
    Grip& g = grips[particles.group[p]];
    g.force_x += particles.fx[p];
    g.force_y += particles.fy[p];
  }
}

void Model::lap(StepStage stage) {
  if (!timing_stages_) return;
  const auto now = std::chrono::steady_clock::now();
  stage_times_[stage] += std::chrono::duration<double>(now - lap_start_).count();
  lap_start_ = now;
}

void Model::compute_forces() {
  if (timing_stages_) lap_start_ = std::chrono::steady_clock::now();
  if (rebuild_needed_ || walls.size() != walls_listed_) rebuild_contacts();
  lap(StepStage::rebuild);
  bond_forces();
  lap(StepStage::bonds);
  record_breaks();
  lap(StepStage::cracks);
  disk_contact_forces();
  lap(StepStage::contacts);
  wall_contact_forces();
  lap(StepStage::walls);
  gather_forces();
  lap(StepStage::gather);
  grip_reactions();
  lap(StepStage::grips);
}

MotionKernel Model::motion_kernel_arguments() {
  const ConstantMasks& mask = constant_masks();
  return MotionKernel{particles.x.data(),
                      particles.y.data(),
                      particles.theta.data(),
                      particles.vx.data(),
                      particles.vy.data(),
                      particles.omega.data(),
                      damping_work.data(),
                      particles.fx.data(),
                      particles.fy.data(),
                      particles.torque.data(),
                      {particles.inv_mass.data(), mask.inv_mass},
                      {particles.inv_inertia.data(), mask.inv_inertia},
                      {particles.radius.data(), mask.radius},
                      particles.fixed.data(),
                      x_ref_.data(),
                      y_ref_.data(),
                      time_step,
                      damping};
}

void Model::move_particles() {
  const MotionKernel kernel = motion_kernel_arguments();
  const InstructionSet set = kernel_instruction_set();
  MotionMaxima maxima;
  for (const MotionMaxima& m :
       for_balanced_ranges<MotionMaxima>(particles.size(), [&](std::size_t begin, std::size_t end) {
         return motion_kernel(kernel, begin, end, set);
       })) {
    maxima.displacement2 = std::max(maxima.displacement2, m.displacement2);
    maxima.step_ratio2 = std::max(maxima.step_ratio2, m.step_ratio2);
  }
  max_displacement_ = std::sqrt(maxima.displacement2);
  last_max_step_ratio_ = std::sqrt(maxima.step_ratio2);
}

void Model::move_walls() {
  const double dt = time_step;
  double wall_move = 0.0;
  for (Wall& w : walls) {
    const Vec2 d = dt * w.velocity;
    w.work_done -= dot(w.force, d);
    w.p1 = w.p1 + d;
    w.p2 = w.p2 + d;
    w.moved_since_rebuild = w.moved_since_rebuild + d;
    wall_move = std::max(wall_move, norm(w.moved_since_rebuild));
  }
  for (Grip& g : grips) g.work_done -= (g.force_x * g.vx + g.force_y * g.vy) * dt;
  if (max_displacement_ + wall_move > 0.5 * skin) rebuild_needed_ = true;
}

void Model::step() {
  compute_forces();
  advance();
}

void Model::advance() {
  if (damping_work.size() != particles.size()) damping_work.assign(particles.size(), 0.0);
  if (x_ref_.size() != particles.size()) rebuild_contacts();
  if (!(time_step > 0.0)) throw Error("model: time step is not set (must be positive)");
  move_particles();
  lap(StepStage::motion);
  move_walls();
  lap(StepStage::boundary);
  time += time_step;
  ++step_count;
  if (timing_stages_) ++stage_times_.steps;
}

void Model::run(std::uint64_t n) {
  for (std::uint64_t s = 0; s < n; ++s) step();
}

namespace {

// Sum of f(k) for k in [0, n) in fixed blocks: the same bits for any thread count.
template <class F>
double fixed_order_sum(std::size_t n, F f) {
  constexpr std::size_t block = 4096;
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<double> partial(blocks, 0.0);
#pragma omp parallel for schedule(static) if (blocks > 1 && n > parallel_min())
  for (std::size_t b = 0; b < blocks; ++b) {
    double s = 0.0;
    const std::size_t end = std::min(n, (b + 1) * block);
    for (std::size_t k = b * block; k < end; ++k) s += f(k);
    partial[b] = s;
  }
  double total = 0.0;
  for (double s : partial) total += s;
  return total;
}

}  // namespace

EnergyLedger Model::energy() const {
  EnergyLedger e;
  const auto& P = particles;
  e.kinetic = fixed_order_sum(P.size(), [&](std::size_t p) {
    return 0.5 * (P.mass[p] * (P.vx[p] * P.vx[p] + P.vy[p] * P.vy[p]) +
                  P.inertia[p] * P.omega[p] * P.omega[p]);
  });
  const auto& B = bonds;
  e.bond_strain = fixed_order_sum(B.size(), [&](std::size_t k) {
    if (B.state[k] != BondState::intact) return 0.0;
    return B.fn[k] * B.fn[k] / (2.0 * B.kn[k]) + B.fs[k] * B.fs[k] / (2.0 * B.ks[k]) +
           B.moment[k] * B.moment[k] / (2.0 * B.kb[k]);
  });
  const auto& C = contacts;
  e.contact_strain = fixed_order_sum(C.size(), [&](std::size_t k) {
    return C.fn[k] * C.fn[k] / (2.0 * C.kn[k]) + C.fs[k] * C.fs[k] / (2.0 * C.ks[k]);
  });
  const auto& W = wall_contacts;
  for (std::size_t k = 0; k < W.size(); ++k)
    e.contact_strain += W.fn[k] * W.fn[k] / (2.0 * W.kn[k]) + W.fs[k] * W.fs[k] / (2.0 * W.ks[k]);
  e.damping_dissipated =
      fixed_order_sum(damping_work.size(), [&](std::size_t p) { return damping_work[p]; });
  double slip = friction_work_retired;
  for (double s : C.slip_work) slip += s;
  for (double s : W.slip_work) slip += s;
  e.friction_dissipated = slip;
  e.bond_break_released = bond_break_energy;
  for (const Wall& w : walls) e.boundary_work += w.work_done;
  for (const Grip& g : grips) e.boundary_work += g.work_done;
  return e;
}

double Model::unbalanced_force_ratio() const {
  const auto& P = particles;
  std::size_t free_count = 0;
  for (std::uint8_t f : P.fixed) free_count += (f == 0);
  const double unbalanced = fixed_order_sum(
      P.size(), [&](std::size_t p) { return P.fixed[p] ? 0.0 : std::hypot(P.fx[p], P.fy[p]); });
  const auto& B = bonds;
  std::size_t active = 0;
  double interaction = fixed_order_sum(B.size(), [&](std::size_t k) {
    return B.state[k] == BondState::intact ? std::hypot(B.force[k].fx, B.force[k].fy) : 0.0;
  });
  active += B.intact_count();
  const auto& C = contacts;
  for (std::size_t k = 0; k < C.size(); ++k)
    if (C.fn[k] > 0.0) {
      interaction += std::hypot(C.force[k].fx, C.force[k].fy);
      ++active;
    }
  if (free_count == 0 || active == 0 || interaction <= 0.0) return 0.0;
  return (unbalanced / static_cast<double>(free_count)) /
         (interaction / static_cast<double>(active));
}

std::uint64_t Model::state_hash() const {
  Fnv1a h;
  h.add(particles.x);
  h.add(particles.y);
  h.add(particles.theta);
  h.add(particles.vx);
  h.add(particles.vy);
  h.add(particles.omega);
  h.add(bonds.fn);
  h.add(bonds.fs);
  h.add(bonds.moment);
  h.add(contacts.fs);
  h.add(contacts.fn);
  h.add(damping_work);
  if (joint_law.kind == JointLaw::Kind::smooth) h.add(contacts.dilation);  // (old hashes unchanged)
  h.add_value(step_count);
  return h.value();
}

}  // namespace demdfn
