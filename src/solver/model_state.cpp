// Serialisation of the complete Model state for checkpoints. Every field that influences a
// later step is written, including the contact lists (their membership and order matter
// for bit-identical continuation) and the rebuild bookkeeping.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "io/binary_stream.hpp"
#include "solver/model.hpp"

namespace demdfn {

namespace {

[[noreturn]] void inconsistent(std::string_view what) {
  throw Error(fmt::format(
      "checkpoint: inconsistent model state ({}): the file is corrupt or was not written by "
      "this version of demdfn",
      what));
}

// The joint set's keys, then its planes (empty when none was recorded, else one per key).
void load_joints(BinaryReader& in, JointSet& joints) {
  std::vector<std::uint64_t> keys;
  std::vector<JointPlane> planes;
  in.vector(keys);
  in.vector(planes);
  if (!planes.empty() && planes.size() != keys.size())
    inconsistent("joint planes and joint pairs of different lengths");
  if (!std::is_sorted(keys.begin(), keys.end()) ||
      std::adjacent_find(keys.begin(), keys.end()) != keys.end())
    inconsistent("joint pairs not sorted and distinct");
  joints.assign(std::move(keys), std::move(planes));
}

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
  out.vector(joints.key_vector());
  out.vector(joints.plane_vector());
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
  bonds.renew_ends_version();  // tables built from the bonds this model had are stale
  contacts_io(in, contacts);
  wall_contacts_io(in, wall_contacts);
  // A wall takes at least 8 + 7 * 16 bytes, a grip 8 + 5 * 8: counts beyond what the rest
  // of the data can hold are refused before anything is allocated.
  walls.resize(in.count(8 + 7 * 16));
  for (Wall& w : walls) wall_io(in, w);
  grips.resize(in.count(8 + 5 * 8));
  for (Grip& g : grips) grip_io(in, g);
  in.vector(cracks);
  load_joints(in, joints);
  in.value(thickness), in.value(damping), in.value(skin), in.value(time_step);
  in.value(contact_friction), in.value(joint_friction), in.value(joint_law),
      in.value(wall_friction_default);
  in.value(contact_stiffness), in.value(bonds.tan_friction);
  in.value(step_count), in.value(time);
  in.vector(damping_work), in.value(friction_work_retired), in.value(bond_break_energy);
  in.value(rebuild_needed_), in.value(rebuild_count_);
  in.vector(x_ref_), in.vector(y_ref_);
  in.value(max_displacement_), in.value(last_max_step_ratio_), in.value(broken_this_step_);
  walls_listed_ = walls.size();  // the wall contacts were saved with the walls
  check_loaded();
}

namespace {

// A bool read as raw bytes must hold 0 or 1 (anything else is undefined behaviour to use).
bool holds_bool(const bool& b) {
  unsigned char v = 0;
  std::memcpy(&v, &b, 1);
  return v <= 1;
}

template <class... Columns>
bool all_sized(std::size_t n, const Columns&... columns) {
  return ((columns.size() == n) && ...);
}

template <class Index>
bool indices_below(const Index& idx, std::size_t n) {
  for (auto v : idx)
    if (v < 0 || static_cast<std::size_t>(v) >= n) return false;
  return true;
}

// An incidence table equals the one built from its interactions (j < 0: one-sided).
template <class I, class J>
bool incidence_matches(const Incidence& inc, std::size_t n, const I& i, const J& j) {
  Incidence fresh;
  fresh.build(n, i, j);
  return inc.offsets == fresh.offsets && inc.entries == fresh.entries;
}

}  // namespace

void Model::check_loaded() const {
  const ParticleStore& P = particles;
  const std::size_t n = P.size();
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    inconsistent("more particles than a model can index");
  if (!all_sized(n, P.y, P.theta, P.vx, P.vy, P.omega, P.fx, P.fy, P.torque, P.radius, P.inv_mass,
                 P.inv_inertia, P.mass, P.inertia, P.fixed, P.type, P.group))
    inconsistent("particle fields of different lengths");
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(P.x[k]) || !std::isfinite(P.y[k]) || !(P.radius[k] > 0.0) ||
        !std::isfinite(P.radius[k]))
      inconsistent(fmt::format("particle {}: position or radius not finite and positive", k));
    if (P.type[k] != ParticleType::regular && P.type[k] != ParticleType::joint)
      inconsistent(fmt::format("particle {}: unknown type", k));
  }
  const BondStore& B = bonds;
  const std::size_t m = B.size();
  if (!all_sized(m, B.j, B.rest_length, B.kn, B.ks, B.kb, B.area, B.bond_radius, B.second_moment,
                 B.tensile_strength, B.cohesion, B.tension_limit, B.moment_factor, B.shear_limit,
                 B.fn, B.fs, B.moment, B.state, B.force))
    inconsistent("bond fields of different lengths");
  if (!indices_below(B.i, n) || !indices_below(B.j, n)) inconsistent("a bond names no particle");
  for (BondState st : B.state)
    if (static_cast<unsigned>(st) > static_cast<unsigned>(BondState::removed))
      inconsistent("unknown bond state");
  if (!B.incidence.offsets.empty() && !incidence_matches(B.incidence, n, B.i, B.j))
    inconsistent("the particles' bond table does not match the bonds");
  const ContactList& C = contacts;
  const std::size_t c = C.size();
  if (!all_sized(c, C.j, C.kind, C.kn, C.ks, C.friction, C.touch_distance, C.fs, C.fn, C.slip_work,
                 C.joint_nx, C.joint_ny, C.joint_touch, C.dilation, C.force))
    inconsistent("contact fields of different lengths");
  if (!indices_below(C.i, n) || !indices_below(C.j, n)) inconsistent("a contact names no particle");
  for (ContactKind kind : C.kind)
    if (kind != ContactKind::regular && kind != ContactKind::joint)
      inconsistent("unknown contact kind");
  if (!incidence_matches(C.incidence, n, C.i, C.j))
    inconsistent("the particles' contact table does not match the contacts");
  const WallContactList& W = wall_contacts;
  const std::size_t w = W.size();
  if (!all_sized(w, W.wall, W.kn, W.ks, W.friction, W.fs, W.fn, W.slip_work, W.force_x, W.force_y,
                 W.torque))
    inconsistent("wall contact fields of different lengths");
  if (!indices_below(W.wall, walls.size()) || !indices_below(W.particle, n))
    inconsistent("a wall contact names no wall or particle");
  const std::vector<std::int32_t> one_sided(w, -1);
  if (!incidence_matches(W.incidence, n, W.particle, one_sided))
    inconsistent("the particles' wall contact table does not match the wall contacts");
  for (const CrackEvent& e : cracks)
    if (e.bond >= m || e.mode == BondState::intact ||
        static_cast<unsigned>(e.mode) > static_cast<unsigned>(BondState::removed))
      inconsistent("a crack event names no broken bond");
  for (std::uint64_t key : joints.keys())
    if ((key >> 32) >= n || (key & 0xFFFFFFFFu) >= n)
      inconsistent("a joint pair names no particle");
  if (static_cast<unsigned>(joint_law.kind) > static_cast<unsigned>(JointLaw::Kind::smooth))
    inconsistent("unknown joint law");
  if (!holds_bool(contact_stiffness.by_modulus) || !holds_bool(rebuild_needed_))
    inconsistent("a flag that is neither true nor false");
  if (!all_sized(n, damping_work) && !damping_work.empty())
    inconsistent("damping work of a different length than the particles");
  if (!(x_ref_.size() == n && y_ref_.size() == n) && !(x_ref_.empty() && y_ref_.empty()))
    inconsistent("reference positions of a different length than the particles");
  if (!(time_step > 0.0) || !std::isfinite(time_step) || !(skin >= 0.0) || !std::isfinite(skin))
    inconsistent("time step or skin not positive and finite");
}

}  // namespace demdfn
