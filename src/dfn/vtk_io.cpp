// VTK XML PolyData (.vtp, ASCII) of a fracture set: one polyline cell per fracture with cell
// data id, set, length, orientation (degrees) and, when every fracture has one, aperture.
// Opens directly in ParaView.
#include <fmt/core.h>

#include "dfn/fracture_io.hpp"

namespace demdfn {

std::string format_vtp(const FractureSet& set) {
  std::size_t points = 0;
  bool all_aperture = !set.fractures.empty();
  for (const auto& f : set.fractures) {
    points += f.points.size();
    all_aperture &= f.aperture.has_value();
  }
  std::string o;
  o += "<?xml version=\"1.0\"?>\n";
  o += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n<PolyData>\n";
  o += fmt::format(
      "<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
      points, set.fractures.size());
  o += "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& f : set.fractures)
    for (Vec2 p : f.points) o += fmt::format("{} {} 0\n", p.x, p.y);
  o += "</DataArray>\n</Points>\n<Lines>\n";
  o += "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t next = 0;
  for (const auto& f : set.fractures) {
    for (std::size_t k = 0; k < f.points.size(); ++k) o += fmt::format("{} ", next++);
    o += '\n';
  }
  o += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  next = 0;
  for (const auto& f : set.fractures) o += fmt::format("{}\n", next += f.points.size());
  o += "</DataArray>\n</Lines>\n<CellData Scalars=\"set\">\n";
  o += "<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n";
  for (const auto& f : set.fractures) o += fmt::format("{}\n", f.id);
  o += "</DataArray>\n<DataArray type=\"Int32\" Name=\"set\" format=\"ascii\">\n";
  for (const auto& f : set.fractures) o += fmt::format("{}\n", f.set);
  o += "</DataArray>\n<DataArray type=\"Float64\" Name=\"length\" format=\"ascii\">\n";
  for (const auto& f : set.fractures) o += fmt::format("{}\n", f.length());
  o += "</DataArray>\n<DataArray type=\"Float64\" Name=\"orientation_deg\" format=\"ascii\">\n";
  for (const auto& f : set.fractures) o += fmt::format("{}\n", f.orientation_deg());
  o += "</DataArray>\n";
  if (all_aperture) {
    o += "<DataArray type=\"Float64\" Name=\"aperture\" format=\"ascii\">\n";
    for (const auto& f : set.fractures) o += fmt::format("{}\n", *f.aperture);
    o += "</DataArray>\n";
  }
  o += "</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return o;
}

}  // namespace demdfn
