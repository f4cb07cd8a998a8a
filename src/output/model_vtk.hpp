// The model state as VTK files (io/vtk_writer.hpp's datasets): particles, bonds, contacts and
// walls, and the frames of a run registered in ParaView series.
#pragma once
#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/vtk_writer.hpp"

namespace demdfn {

class Model;

// Particles: PointData id, radius, velocity (3), omega, theta, force (3), contacts, type,
// fixed. `contacts` holds M_i per particle (contact_counts()).
VtkPoints particles_vtk(const Model& model, const std::vector<std::int32_t>& contacts);
void write_particles_vtu(const std::filesystem::path& path, const Model& model,
                         const std::vector<std::int32_t>& contacts);

// Bonds: the points are the particle centres (point k = particle k), line k = bond k from
// centre i to centre j. CellData id, state (BondState code), fn, fs, moment.
VtkPolyLines bonds_vtk(const Model& model);
void write_bonds_vtp(const std::filesystem::path& path, const Model& model);

// Touching unbonded disk pairs (touching_pairs()): points are particle centres, one line per
// pair. CellData i, j, kind (ContactKind code), overlap, fn, fs (fn and fs from the contact
// list at the last force evaluation, 0 for a pair not in the list).
VtkPolyLines contacts_vtk(const Model& model);
void write_contacts_vtp(const std::filesystem::path& path, const Model& model);

// Walls: one line per wall (two points each), in Model::walls order. CellData id, velocity
// (3), force (3), work.
VtkPolyLines walls_vtk(const Model& model);
void write_walls_vtp(const std::filesystem::path& path, const Model& model);

// Files of one VTK frame; empty paths for streams not written.
struct VtkFrameFiles {
  std::filesystem::path particles, bonds, contacts, walls;
};

// Writes one frame into <folder>/vtk/<stream>_<step, 9 digits>.vt? (particles, bonds,
// contacts, and walls when the model has walls), registers them in `series` (whose folder
// should be `folder`) at the model time, and rewrites the .pvd files.
VtkFrameFiles write_vtk_frame(const std::filesystem::path& folder, const Model& model,
                              const std::vector<std::int32_t>& contacts, PvdSeries& series);

}  // namespace demdfn
