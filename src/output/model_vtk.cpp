#include "output/model_vtk.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "measure/contact_counting.hpp"
#include "solver/model.hpp"

namespace demdfn {

VtkPoints particles_vtk(const Model& model, const std::vector<std::int32_t>& contacts) {
  const ParticleStore& P = model.particles;
  const std::size_t n = P.size();
  if (contacts.size() != n)
    throw Error(
        fmt::format("vtk particles: {} contact counts for {} particles", contacts.size(), n));
  VtkPoints v;
  v.reserve(n);
  for (std::size_t p = 0; p < n; ++p) v.add_point(P.x[p], P.y[p]);
  std::vector<std::int32_t> id(n), type(n), fixed(n);
  for (std::size_t p = 0; p < n; ++p) {
    id[p] = static_cast<std::int32_t>(p);
    type[p] = static_cast<std::int32_t>(P.type[p]);
    fixed[p] = static_cast<std::int32_t>(P.fixed[p]);
  }
  v.point_data.add("id", std::move(id));
  v.point_data.add("radius", P.radius);
  v.point_data.add_vector("velocity", P.vx, P.vy);
  v.point_data.add("omega", P.omega);
  v.point_data.add("theta", P.theta);
  v.point_data.add_vector("force", P.fx, P.fy);
  v.point_data.add("contacts", contacts);
  v.point_data.add("type", std::move(type));
  v.point_data.add("fixed", std::move(fixed));
  return v;
}

void write_particles_vtu(const std::filesystem::path& path, const Model& model,
                         const std::vector<std::int32_t>& contacts) {
  particles_vtk(model, contacts).write(path);
}

namespace {

VtkPolyLines centres(const Model& model) {
  VtkPolyLines v;
  const ParticleStore& P = model.particles;
  v.reserve_points(P.size());
  for (std::size_t p = 0; p < P.size(); ++p) v.add_point(P.x[p], P.y[p]);
  return v;
}

void check_pair(std::int64_t a, std::int64_t b, std::size_t n, const char* what, std::size_t k) {
  if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= n || static_cast<std::size_t>(b) >= n)
    throw Error(fmt::format("vtk: {} {} joins particles {} and {}, but the model has {}", what, k,
                            a, b, n));
}

}  // namespace

VtkPolyLines bonds_vtk(const Model& model) {
  const BondStore& B = model.bonds;
  const std::size_t m = B.size();
  VtkPolyLines v = centres(model);
  std::vector<std::int32_t> id(m), state(m);
  for (std::size_t k = 0; k < m; ++k) {
    check_pair(B.i[k], B.j[k], model.particles.size(), "bond", k);
    v.add_line(static_cast<std::size_t>(B.i[k]), static_cast<std::size_t>(B.j[k]));
    id[k] = static_cast<std::int32_t>(k);
    state[k] = static_cast<std::int32_t>(B.state[k]);
  }
  v.cell_data.add("id", std::move(id));
  v.cell_data.add("state", std::move(state));
  v.cell_data.add("fn", B.fn);
  v.cell_data.add("fs", B.fs);
  v.cell_data.add("moment", B.moment);
  return v;
}

void write_bonds_vtp(const std::filesystem::path& path, const Model& model) {
  bonds_vtk(model).write(path);
}

VtkPolyLines contacts_vtk(const Model& model) {
  const std::vector<TouchingPair> pairs = touching_pairs(model);
  const ContactList& C = model.contacts;
  VtkPolyLines v = centres(model);
  const std::size_t m = pairs.size();
  std::vector<std::int32_t> ci(m), cj(m), kind(m);
  std::vector<double> overlap(m), fn(m, 0.0), fs(m, 0.0);
  // Both the pairs and the contact list are sorted by (i, j): one merge finds the forces.
  std::size_t o = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const TouchingPair& t = pairs[k];
    v.add_line(static_cast<std::size_t>(t.i), static_cast<std::size_t>(t.j));
    ci[k] = t.i;
    cj[k] = t.j;
    kind[k] = static_cast<std::int32_t>(t.kind);
    overlap[k] = t.overlap;
    const std::uint64_t key = Model::pair_key(t.i, t.j);
    while (o < C.size() && Model::pair_key(C.i[o], C.j[o]) < key) ++o;
    if (o < C.size() && Model::pair_key(C.i[o], C.j[o]) == key) {
      fn[k] = C.fn[o];
      fs[k] = C.fs[o];
    }
  }
  v.cell_data.add("i", std::move(ci));
  v.cell_data.add("j", std::move(cj));
  v.cell_data.add("kind", std::move(kind));
  v.cell_data.add("overlap", std::move(overlap));
  v.cell_data.add("fn", std::move(fn));
  v.cell_data.add("fs", std::move(fs));
  return v;
}

void write_contacts_vtp(const std::filesystem::path& path, const Model& model) {
  contacts_vtk(model).write(path);
}

VtkPolyLines walls_vtk(const Model& model) {
  VtkPolyLines v;
  const std::size_t nw = model.walls.size();
  std::vector<std::int32_t> id(nw);
  std::vector<double> vx(nw), vy(nw), fx(nw), fy(nw), work(nw);
  for (std::size_t w = 0; w < nw; ++w) {
    const Wall& wall = model.walls[w];
    v.add_segment(wall.p1, wall.p2);
    id[w] = static_cast<std::int32_t>(w);
    vx[w] = wall.velocity.x;
    vy[w] = wall.velocity.y;
    fx[w] = wall.force.x;
    fy[w] = wall.force.y;
    work[w] = wall.work_done;
  }
  v.cell_data.add("id", std::move(id));
  v.cell_data.add_vector("velocity", vx, vy);
  v.cell_data.add_vector("force", fx, fy);
  v.cell_data.add("work", std::move(work));
  return v;
}

void write_walls_vtp(const std::filesystem::path& path, const Model& model) {
  walls_vtk(model).write(path);
}

VtkFrameFiles write_vtk_frame(const std::filesystem::path& folder, const Model& model,
                              const std::vector<std::int32_t>& contacts, PvdSeries& series) {
  const std::filesystem::path dir = folder / "vtk";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("cannot create folder '{}': {}", dir.string(), ec.message()));
  const std::string tag = fmt::format("{:09d}", model.step_count);
  VtkFrameFiles f;
  f.particles = dir / fmt::format("particles_{}.vtu", tag);
  f.bonds = dir / fmt::format("bonds_{}.vtp", tag);
  f.contacts = dir / fmt::format("contacts_{}.vtp", tag);
  write_particles_vtu(f.particles, model, contacts);
  write_bonds_vtp(f.bonds, model);
  write_contacts_vtp(f.contacts, model);
  series.add("particles", model.time, f.particles);
  series.add("bonds", model.time, f.bonds);
  series.add("contacts", model.time, f.contacts);
  if (!model.walls.empty()) {
    f.walls = dir / fmt::format("walls_{}.vtp", tag);
    write_walls_vtp(f.walls, model);
    series.add("walls", model.time, f.walls);
  }
  series.write();
  return f;
}

}  // namespace demdfn
