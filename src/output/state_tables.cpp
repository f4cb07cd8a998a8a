#include "output/state_tables.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "solver/model.hpp"

namespace demdfn {

void write_particles_csv(const std::filesystem::path& path, const Model& model,
                         const std::vector<std::int32_t>& contacts) {
  const ParticleStore& P = model.particles;
  if (contacts.size() != P.size())
    throw Error(fmt::format("particles table '{}': {} contact counts for {} particles",
                            path.string(), contacts.size(), P.size()));
  CsvWriter csv(path, {"id", "x", "y", "r", "vx", "vy", "omega", "theta", "fx", "fy", "contacts",
                       "type", "fixed"});
  for (std::size_t p = 0; p < P.size(); ++p)
    csv.row(p, P.x[p], P.y[p], P.radius[p], P.vx[p], P.vy[p], P.omega[p], P.theta[p], P.fx[p],
            P.fy[p], contacts[p], static_cast<int>(P.type[p]), static_cast<int>(P.fixed[p]));
  csv.close();
}

void write_bonds_csv(const std::filesystem::path& path, const Model& model) {
  const BondStore& B = model.bonds;
  CsvWriter csv(path, {"id", "i", "j", "state", "fn", "fs", "moment", "kn", "ks",
                       "tensile_strength", "cohesion"});
  for (std::size_t k = 0; k < B.size(); ++k)
    csv.row(k, B.i[k], B.j[k], to_string(B.state[k]), B.fn[k], B.fs[k], B.moment[k], B.kn[k],
            B.ks[k], B.tensile_strength[k], B.cohesion[k]);
  csv.close();
}

void write_cracks_csv(const std::filesystem::path& path, const Model& model) {
  CsvWriter csv(path, {"step", "time", "x", "y", "bond", "mode"});
  for (const CrackEvent& e : model.cracks)
    csv.row(e.step, e.time, e.x, e.y, e.bond, to_string(e.mode));
  csv.close();
}

void write_walls_csv(const std::filesystem::path& path, const Model& model) {
  CsvWriter csv(path, {"name", "x1", "y1", "x2", "y2", "vx", "vy", "force_x", "force_y", "work"});
  for (const Wall& w : model.walls)
    csv.row(w.name, w.p1.x, w.p1.y, w.p2.x, w.p2.y, w.velocity.x, w.velocity.y, w.force.x,
            w.force.y, w.work_done);
  csv.close();
}

void write_grips_csv(const std::filesystem::path& path, const Model& model) {
  CsvWriter csv(path, {"name", "vx", "vy", "force_x", "force_y", "work"});
  for (const Grip& g : model.grips) csv.row(g.name, g.vx, g.vy, g.force_x, g.force_y, g.work_done);
  csv.close();
}

}  // namespace demdfn
