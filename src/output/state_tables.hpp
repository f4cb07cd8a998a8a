// CSV tables of the model state (docs/outputs.md lists every column and unit):
//   particles.csv  id,x,y,r,vx,vy,omega,theta,fx,fy,contacts,type,fixed
//   bonds.csv      id,i,j,state,fn,fs,moment,kn,ks,tensile_strength,cohesion
//   cracks.csv     step,time,x,y,bond,mode
//   walls.csv      name,x1,y1,x2,y2,vx,vy,force_x,force_y,work
//   grips.csv      name,vx,vy,force_x,force_y,work
// Rows are in store order (row k is particle / bond / event / wall k). Every writer throws
// demdfn::Error naming the file when it cannot be written.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

namespace demdfn {

class Model;

// `contacts` holds M_i per particle (contact_counts()); it must have one value per particle.
void write_particles_csv(const std::filesystem::path& path, const Model& model,
                         const std::vector<std::int32_t>& contacts);
void write_bonds_csv(const std::filesystem::path& path, const Model& model);
void write_cracks_csv(const std::filesystem::path& path, const Model& model);
void write_walls_csv(const std::filesystem::path& path, const Model& model);
void write_grips_csv(const std::filesystem::path& path, const Model& model);

}  // namespace demdfn
