#include "io/vtk_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <system_error>

#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace demdfn {

namespace {

using Out = std::back_insert_iterator<std::string>;

std::string xml_escape(std::string_view s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      case '\'':
        r += "&apos;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

// Writes values, `per_line` to a line, each line indented.
template <class T>
void write_values(std::string& s, const std::vector<T>& v, std::size_t per_line) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    s += (k % per_line == 0) ? "\n          " : " ";
    if constexpr (std::is_same_v<T, std::uint8_t>)
      fmt::format_to(Out(s), "{}", static_cast<unsigned>(v[k]));
    else
      fmt::format_to(Out(s), "{}", v[k]);
  }
  s += "\n        ";
}

template <class T>
void write_data_array(std::string& s, const char* type, const std::string& name, int components,
                      const std::vector<T>& v) {
  s += fmt::format("        <DataArray type=\"{}\"", type);
  if (!name.empty()) s += fmt::format(" Name=\"{}\"", xml_escape(name));
  if (components != 1) s += fmt::format(" NumberOfComponents=\"{}\"", components);
  s += " format=\"ascii\">";
  write_values(s, v, static_cast<std::size_t>(std::max(components, 1)) * (components == 1 ? 6 : 1));
  s += "</DataArray>\n";
}

void check_finite(const std::vector<double>& v, const std::string& what,
                  const std::filesystem::path& path) {
  for (std::size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      throw Error(
          fmt::format("cannot write '{}': {} value {} is {}, which VTK readers cannot "
                      "parse (the model state is not finite; the CSV tables keep it)",
                      path.string(), what, k, v[k]));
}

void write_arrays(std::string& s, const char* section, const VtkArrays& arrays, std::size_t tuples,
                  const std::filesystem::path& path) {
  if (arrays.empty()) {
    s += fmt::format("      <{} />\n", section);
    return;
  }
  s += fmt::format("      <{}>\n", section);
  for (const VtkArray& a : arrays.arrays()) {
    if (a.tuples() != tuples)
      throw Error(fmt::format("cannot write '{}': {} array '{}' has {} tuples, expected {}",
                              path.string(), section, a.name, a.tuples(), tuples));
    std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if constexpr (std::is_same_v<T, double>) check_finite(v, "array '" + a.name + "'", path);
          write_data_array(s, a.vtk_type(), a.name, a.components, v);
        },
        a.values);
  }
  s += fmt::format("      </{}>\n", section);
}

void write_points(std::string& s, const std::vector<double>& xyz,
                  const std::filesystem::path& path) {
  check_finite(xyz, "point coordinate", path);
  s += "      <Points>\n";
  write_data_array(s, "Float64", "Points", 3, xyz);
  s += "      </Points>\n";
}

std::string header(const char* type) {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"{}\" version=\"0.1\" byte_order=\"LittleEndian\">\n",
      type);
}

std::string fmt_double(double v) {
  return fmt::format("{}", v);
}

}  // namespace

// ---- VtkArray / VtkArrays ------------------------------------------------------------------

std::size_t VtkArray::size() const {
  return std::visit([](const auto& v) { return v.size(); }, values);
}

const char* VtkArray::vtk_type() const {
  switch (values.index()) {
    case 0:
      return "Float64";
    case 1:
      return "Int32";
    case 2:
      return "Int64";
    default:
      return "UInt8";
  }
}

void VtkArrays::push(VtkArray a) {
  if (a.name.empty()) throw Error("vtk: a data array needs a name");
  if (a.components < 1)
    throw Error(fmt::format("vtk: array '{}' needs at least one component", a.name));
  if (a.size() % static_cast<std::size_t>(a.components) != 0)
    throw Error(fmt::format("vtk: array '{}' has {} values, not a multiple of {} components",
                            a.name, a.size(), a.components));
  if (find(a.name) != nullptr) throw Error(fmt::format("vtk: duplicate array name '{}'", a.name));
  arrays_.push_back(std::move(a));
}

void VtkArrays::add(std::string name, std::vector<double> values, int components) {
  push({std::move(name), components, std::move(values)});
}
void VtkArrays::add(std::string name, std::vector<std::int32_t> values, int components) {
  push({std::move(name), components, std::move(values)});
}
void VtkArrays::add(std::string name, std::vector<std::int64_t> values, int components) {
  push({std::move(name), components, std::move(values)});
}
void VtkArrays::add(std::string name, std::vector<std::uint8_t> values, int components) {
  push({std::move(name), components, std::move(values)});
}

void VtkArrays::add_vector(std::string name, std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size())
    throw Error(
        fmt::format("vtk: vector array '{}' has {} x and {} y values", name, x.size(), y.size()));
  std::vector<double> v(3 * x.size(), 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    v[3 * k] = x[k];
    v[3 * k + 1] = y[k];
  }
  add(std::move(name), std::move(v), 3);
}

const VtkArray* VtkArrays::find(const std::string& name) const {
  for (const VtkArray& a : arrays_)
    if (a.name == name) return &a;
  return nullptr;
}

// ---- VtkPoints -----------------------------------------------------------------------------

std::size_t VtkPoints::add_point(double x, double y, double z) {
  xyz_.insert(xyz_.end(), {x, y, z});
  return size() - 1;
}

void VtkPoints::write(const std::filesystem::path& path) const {
  const std::size_t n = size();
  std::string s = header("UnstructuredGrid");
  s += "  <UnstructuredGrid>\n";
  s += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  write_arrays(s, "PointData", point_data, n, path);
  s += "      <CellData />\n";
  write_points(s, xyz_, path);
  std::vector<std::int64_t> conn(n), offsets(n);
  std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
  for (std::size_t k = 0; k < n; ++k) {
    conn[k] = static_cast<std::int64_t>(k);
    offsets[k] = static_cast<std::int64_t>(k + 1);
  }
  s += "      <Cells>\n";
  write_data_array(s, "Int64", "connectivity", 1, conn);
  write_data_array(s, "Int64", "offsets", 1, offsets);
  write_data_array(s, "UInt8", "types", 1, types);
  s += "      </Cells>\n";
  s += "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_text_file(path, s);
}

// ---- VtkPolyLines --------------------------------------------------------------------------

std::size_t VtkPolyLines::add_point(double x, double y, double z) {
  xyz_.insert(xyz_.end(), {x, y, z});
  return points() - 1;
}

std::size_t VtkPolyLines::add_line(std::size_t a, std::size_t b) {
  return add_polyline({a, b});
}

std::size_t VtkPolyLines::add_polyline(const std::vector<std::size_t>& pts) {
  if (pts.size() < 2) throw Error("vtk: a line needs at least two points");
  for (std::size_t p : pts)
    if (p >= points())
      throw Error(fmt::format("vtk: line point {} does not exist ({} points)", p, points()));
  for (std::size_t p : pts) connectivity_.push_back(static_cast<std::int64_t>(p));
  offsets_.push_back(static_cast<std::int64_t>(connectivity_.size()));
  return lines() - 1;
}

std::size_t VtkPolyLines::add_segment(Vec2 a, Vec2 b) {
  const std::size_t pa = add_point(a);
  const std::size_t pb = add_point(b);
  return add_line(pa, pb);
}

void VtkPolyLines::write(const std::filesystem::path& path) const {
  std::string s = header("PolyData");
  s += "  <PolyData>\n";
  s += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
      points(), lines());
  write_arrays(s, "PointData", point_data, points(), path);
  write_arrays(s, "CellData", cell_data, lines(), path);
  write_points(s, xyz_, path);
  s += "      <Lines>\n";
  write_data_array(s, "Int64", "connectivity", 1, connectivity_);
  write_data_array(s, "Int64", "offsets", 1, offsets_);
  s += "      </Lines>\n";
  s += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  write_text_file(path, s);
}

// ---- VtkImage ------------------------------------------------------------------------------

VtkImage::VtkImage(std::size_t nx, std::size_t ny, double x0, double y0, double dx, double dy)
    : nx_(nx), ny_(ny), x0_(x0), y0_(y0), dx_(dx), dy_(dy) {
  if (nx == 0 || ny == 0) throw Error("vtk: an image needs at least one point in each direction");
  if (!(dx > 0.0) || !(dy > 0.0) || !std::isfinite(dx) || !std::isfinite(dy) ||
      !std::isfinite(x0) || !std::isfinite(y0))
    throw Error("vtk: image spacing must be positive and origin finite");
}

std::size_t VtkImage::cell_count() const {
  const std::size_t cx = nx_ > 1 ? nx_ - 1 : 1;
  const std::size_t cy = ny_ > 1 ? ny_ - 1 : 1;
  return cx * cy;
}

void VtkImage::write(const std::filesystem::path& path) const {
  const std::string extent = fmt::format("0 {} 0 {} 0 0", nx_ - 1, ny_ - 1);
  std::string s = header("ImageData");
  s += fmt::format("  <ImageData WholeExtent=\"{}\" Origin=\"{} {} 0\" Spacing=\"{} {} 1\">\n",
                   extent, fmt_double(x0_), fmt_double(y0_), fmt_double(dx_), fmt_double(dy_));
  s += fmt::format("    <Piece Extent=\"{}\">\n", extent);
  write_arrays(s, "PointData", point_data, point_count(), path);
  write_arrays(s, "CellData", cell_data, cell_count(), path);
  s += "    </Piece>\n  </ImageData>\n</VTKFile>\n";
  write_text_file(path, s);
}

// ---- PvdSeries -----------------------------------------------------------------------------

PvdSeries::PvdSeries(std::filesystem::path folder) : folder_(std::move(folder)) {}

void PvdSeries::add(const std::string& stream, double time, const std::filesystem::path& file) {
  if (stream.empty()) throw Error("pvd: a stream needs a name");
  namespace fs = std::filesystem;
  const fs::path base = fs::absolute(folder_).lexically_normal();
  const fs::path target = fs::absolute(file).lexically_normal();
  fs::path rel = target.lexically_relative(base);
  if (rel.empty()) rel = target;
  const std::string name = rel.generic_string();
  auto& entries = streams_[stream];
  for (Entry& e : entries)
    if (e.file == name) {
      e.time = time;
      return;
    }
  entries.push_back({time, name});
}

std::vector<std::string> PvdSeries::streams() const {
  std::vector<std::string> names;
  for (const auto& [name, entries] : streams_) names.push_back(name);
  return names;
}

const std::vector<PvdSeries::Entry>& PvdSeries::entries(const std::string& stream) const {
  static const std::vector<Entry> none;
  const auto it = streams_.find(stream);
  return it == streams_.end() ? none : it->second;
}

std::filesystem::path PvdSeries::pvd_path(const std::string& stream) const {
  return folder_ / (stream + ".pvd");
}

void PvdSeries::write() const {
  for (const auto& [name, entries] : streams_) {
    std::string s =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    for (const Entry& e : entries) {
      if (!std::isfinite(e.time))
        throw Error(fmt::format("cannot write '{}': time {} of '{}' is not finite",
                                pvd_path(name).string(), e.time, e.file));
      s += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\" />\n",
                       fmt_double(e.time), xml_escape(e.file));
    }
    s += "  </Collection>\n</VTKFile>\n";
    write_text_file(pvd_path(name), s);
  }
}

}  // namespace demdfn
