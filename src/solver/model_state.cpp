// Serialisation of the complete Model state for checkpoints. Every field that influences a
// later step is written, including the contact lists (their membership and order matter
// for bit-identical continuation) and the rebuild bookkeeping.
#include "io/binary_stream.hpp"
#include "solver/model.hpp"

namespace demdfn {

namespace {

template <class Stream, class Store>
void particles_io(Stream& s, Store& P) {
  s.vector(P.x), s.vector(P.y), s.vector(P.theta);
  s.vector(P.vx), s.vector(P.vy), s.vector(P.omega);
  s.vector(P.fx), s.vector(P.fy), s.vector(P.torque);
  s.vector(P.radius), s.vector(P.inv_mass), s.vector(P.inv_inertia);
  s.vector(P.mass), s.vector(P.inertia), s.vector(P.fixed), s.vector(P.type), s.vector(P.group);
}

template <class Stream, class Store>
void bonds_io(Stream& s, Store& B) {
  s.vector(B.i), s.vector(B.j), s.vector(B.rest_length), s.vector(B.kn), s.vector(B.ks);
  s.vector(B.kb), s.vector(B.area), s.vector(B.bond_radius), s.vector(B.second_moment);
  s.vector(B.tensile_strength), s.vector(B.cohesion), s.value(B.tan_friction);
  s.vector(B.tension_limit), s.vector(B.moment_factor), s.vector(B.shear_limit);
  s.vector(B.fn), s.vector(B.fs), s.vector(B.moment), s.vector(B.state), s.vector(B.force);
  s.vector(B.incidence.offsets), s.vector(B.incidence.entries);
}

template <class Stream, class List>
void contacts_io(Stream& s, List& C) {
  s.vector(C.i), s.vector(C.j), s.vector(C.kind), s.vector(C.kn), s.vector(C.ks);
  s.vector(C.friction), s.vector(C.touch_distance), s.vector(C.fs), s.vector(C.fn);
  s.vector(C.slip_work), s.vector(C.joint_nx), s.vector(C.joint_ny), s.vector(C.joint_touch);
  s.vector(C.dilation), s.vector(C.force);
  s.vector(C.incidence.offsets), s.vector(C.incidence.entries);
}

template <class Stream, class List>
void wall_contacts_io(Stream& s, List& W) {
  s.vector(W.wall), s.vector(W.particle), s.vector(W.kn), s.vector(W.ks), s.vector(W.friction);
  s.vector(W.fs), s.vector(W.fn), s.vector(W.slip_work), s.vector(W.force_x), s.vector(W.force_y);
  s.vector(W.torque), s.vector(W.incidence.offsets), s.vector(W.incidence.entries);
}

template <class Stream, class W>
void wall_io(Stream& s, W& w) {
  s.string(w.name);
  s.value(w.p1), s.value(w.p2), s.value(w.velocity), s.value(w.friction), s.value(w.force);
  s.value(w.moved_since_rebuild), s.value(w.work_done);
}

template <class Stream, class G>
void grip_io(Stream& s, G& g) {
  s.string(g.name);
  s.value(g.vx), s.value(g.vy), s.value(g.force_x), s.value(g.force_y), s.value(g.work_done);
}

}  // namespace

void Model::save(BinaryWriter& out) const {
  particles_io(out, particles);
  bonds_io(out, bonds);
  contacts_io(out, contacts);
  wall_contacts_io(out, wall_contacts);
  out.value<std::uint64_t>(walls.size());
  for (const Wall& w : walls) wall_io(out, w);
  out.value<std::uint64_t>(grips.size());
  for (const Grip& g : grips) grip_io(out, g);
  out.vector(cracks);
  out.vector(joint_pairs);
  out.vector(joint_planes);
  out.value(thickness), out.value(damping), out.value(skin), out.value(time_step);
  out.value(contact_friction), out.value(joint_friction), out.value(joint_law),
      out.value(wall_friction_default);
  // The bond friction a second time: the slot of a former copy in Model, kept so that
  // checkpoints keep their layout.
  out.value(contact_stiffness), out.value(bonds.tan_friction);
  out.value(step_count), out.value(time);
  out.vector(damping_work), out.value(friction_work_retired), out.value(bond_break_energy);
  out.value(rebuild_needed_), out.value(rebuild_count_);
  out.vector(x_ref_), out.vector(y_ref_);
  out.value(max_displacement_), out.value(last_max_step_ratio_), out.value(broken_this_step_);
}

void Model::load(BinaryReader& in) {
  masks_.valid = false;  // the per-item constants are read again
  particles_io(in, particles);
  bonds_io(in, bonds);
  contacts_io(in, contacts);
  wall_contacts_io(in, wall_contacts);
  walls.resize(in.value<std::uint64_t>());
  for (Wall& w : walls) wall_io(in, w);
  grips.resize(in.value<std::uint64_t>());
  for (Grip& g : grips) grip_io(in, g);
  in.vector(cracks);
  in.vector(joint_pairs);
  in.vector(joint_planes);
  in.value(thickness), in.value(damping), in.value(skin), in.value(time_step);
  in.value(contact_friction), in.value(joint_friction), in.value(joint_law),
      in.value(wall_friction_default);
  in.value(contact_stiffness), in.value(bonds.tan_friction);
  in.value(step_count), in.value(time);
  in.vector(damping_work), in.value(friction_work_retired), in.value(bond_break_energy);
  in.value(rebuild_needed_), in.value(rebuild_count_);
  in.vector(x_ref_), in.vector(y_ref_);
  in.value(max_displacement_), in.value(last_max_step_ratio_), in.value(broken_this_step_);
}

}  // namespace demdfn
