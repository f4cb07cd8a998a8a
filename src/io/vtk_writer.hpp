// VTK XML files for ParaView (ASCII; doubles written in their shortest round-trip form, so
// positions keep full precision):
//   VtkPoints     a point cloud, written as an UnstructuredGrid (.vtu) of VTK_VERTEX cells;
//   VtkPolyLines  segments and polylines, written as PolyData (.vtp);
//   VtkImage      a regular 2D grid, written as ImageData (.vti);
//   PvdSeries     ParaView collections (.pvd) of time-stamped files, one per stream.
// Each dataset carries named data arrays (VtkArrays): Float64, Int32, Int64 or UInt8, with
// one or more components per tuple. They know nothing of the model: output/model_vtk.hpp
// builds the particles, bonds, contacts and walls on them. All writers throw demdfn::Error
// naming the file on failure.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "core/column.hpp"
#include "core/vec2.hpp"

namespace demdfn {

struct VtkArray {
  using Values = std::variant<std::vector<double>, std::vector<std::int32_t>,
                              std::vector<std::int64_t>, std::vector<std::uint8_t>>;
  std::string name;
  int components = 1;
  Values values;

  std::size_t size() const;  // number of values (tuples * components)
  std::size_t tuples() const { return size() / static_cast<std::size_t>(components); }
  const char* vtk_type() const;  // "Float64", "Int32", "Int64", "UInt8"
};

class VtkArrays {
 public:
  // Adds an array; values are tuple-major (x0 y0 z0 x1 y1 z1 ...). Throws on a duplicate
  // name, an empty name, components < 1 or a size that is not a multiple of components.
  void add(std::string name, std::vector<double> values, int components = 1);
  void add(std::string name, std::vector<std::int32_t> values, int components = 1);
  void add(std::string name, std::vector<std::int64_t> values, int components = 1);
  void add(std::string name, std::vector<std::uint8_t> values, int components = 1);
  // A copy of a model field.
  void add(std::string name, const Column<double>& values, int components = 1) {
    add(std::move(name), std::vector<double>(values.begin(), values.end()), components);
  }
  // A 3-component Float64 vector array (x, y, 0) from two equally long columns.
  void add_vector(std::string name, std::span<const double> x, std::span<const double> y);

  const std::vector<VtkArray>& arrays() const { return arrays_; }
  const VtkArray* find(const std::string& name) const;
  bool empty() const { return arrays_.empty(); }
  std::size_t size() const { return arrays_.size(); }

 private:
  void push(VtkArray a);
  std::vector<VtkArray> arrays_;
};

// Point cloud (.vtu): point k is vertex cell k; point_data has one tuple per point.
class VtkPoints {
 public:
  void reserve(std::size_t n) { xyz_.reserve(3 * n); }
  std::size_t add_point(double x, double y, double z = 0.0);
  std::size_t size() const { return xyz_.size() / 3; }
  const std::vector<double>& coordinates() const { return xyz_; }

  VtkArrays point_data;

  void write(const std::filesystem::path& path) const;

 private:
  std::vector<double> xyz_;
};

// Lines and polylines (.vtp): cell k is the k-th line added; point_data has one tuple per
// point, cell_data one per line.
class VtkPolyLines {
 public:
  void reserve_points(std::size_t n) { xyz_.reserve(3 * n); }
  std::size_t add_point(double x, double y, double z = 0.0);
  std::size_t add_point(Vec2 p) { return add_point(p.x, p.y); }
  // A two-point line between existing points; returns the cell index.
  std::size_t add_line(std::size_t a, std::size_t b);
  // A line through existing points (at least two); returns the cell index.
  std::size_t add_polyline(const std::vector<std::size_t>& points);
  // Adds both end points and the line; returns the cell index.
  std::size_t add_segment(Vec2 a, Vec2 b);

  std::size_t points() const { return xyz_.size() / 3; }
  std::size_t lines() const { return offsets_.size(); }

  VtkArrays point_data;
  VtkArrays cell_data;

  void write(const std::filesystem::path& path) const;

 private:
  std::vector<double> xyz_;
  std::vector<std::int64_t> connectivity_, offsets_;  // offsets: end of each line
};

// Regular grid (.vti) of nx * ny points at (x0 + a dx, y0 + b dy); point index a + nx b
// (x fastest). point_data has nx * ny tuples; cell_data one per pixel between four points,
// (nx - 1) * (ny - 1) tuples (a single row or column of points has nx - 1 or ny - 1 cells).
class VtkImage {
 public:
  VtkImage(std::size_t nx, std::size_t ny, double x0, double y0, double dx, double dy);

  std::size_t nx() const { return nx_; }
  std::size_t ny() const { return ny_; }
  std::size_t point_count() const { return nx_ * ny_; }
  std::size_t cell_count() const;

  VtkArrays point_data;
  VtkArrays cell_data;

  void write(const std::filesystem::path& path) const;

 private:
  std::size_t nx_, ny_;
  double x0_, y0_, dx_, dy_;
};

// ParaView collections: for each stream (e.g. "particles", "bonds") the list of
// (time, file) entries, written as <folder>/<stream>.pvd with paths relative to the folder.
class PvdSeries {
 public:
  struct Entry {
    double time = 0.0;
    std::string file;  // relative to the folder, '/' separated
  };

  explicit PvdSeries(std::filesystem::path folder);

  // Registers a file (absolute, or relative to the current directory like any path). A file
  // already in the stream gets the new time instead of a second entry.
  void add(const std::string& stream, double time, const std::filesystem::path& file);
  // Writes every stream's .pvd (rewritten whole each time, so it is valid after each frame).
  void write() const;

  const std::filesystem::path& folder() const { return folder_; }
  std::vector<std::string> streams() const;
  const std::vector<Entry>& entries(const std::string& stream) const;
  std::filesystem::path pvd_path(const std::string& stream) const;

 private:
  std::filesystem::path folder_;
  std::map<std::string, std::vector<Entry>> streams_;
};

}  // namespace demdfn
