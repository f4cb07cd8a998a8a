// Coordination maps as CSV, PNG (plot::FieldMap) and VTI.
#include "output/map_outputs.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk_writer.hpp"
#include "plot/field_map.hpp"

namespace demdfn {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

void write_map_csv(const std::filesystem::path& path, const CoordinationMap& map,
                   const std::vector<MauldonEstimate>* mauldon) {
  std::vector<std::string> cols{"x",        "y",   "value", "members", "flag",
                                "porosity", "sxx", "sxy",   "syy"};
  if (mauldon)
    for (const char* c : {"mauldon_n", "mauldon_m", "p21", "p20", "mauldon_mean_length"})
      cols.emplace_back(c);
  CsvWriter csv(path, cols);
  for (std::size_t k = 0; k < map.windows.size(); ++k) {
    const WindowMeasurement& w = map.windows[k];
    csv.field(w.circle.centre.x);
    csv.field(w.circle.centre.y);
    csv.field(w.defined ? w.value : kNaN);
    csv.field(w.members());
    csv.field(static_cast<int>(map.flags[k]));
    csv.field(w.porosity);
    csv.field(w.stress[0]);
    csv.field(0.5 * (w.stress[1] + w.stress[2]));
    csv.field(w.stress[3]);
    if (mauldon) {
      const MauldonEstimate& e = (*mauldon)[k];
      csv.field(e.ends_inside);
      csv.field(e.intersections);
      csv.field(e.p21);
      csv.field(e.p20);
      csv.field(e.mean_length_defined ? e.mean_length : kNaN);
    }
    csv.end_row();
  }
  csv.close();
}

namespace {

// The map's picture raster: one cell per window on a square layout; on a hexagonal one, two
// half-width cells per window with the shifted rows offset by one (a brick pattern).
plot::FieldMap field_of(const CoordinationMap& map) {
  const WindowLayout& l = map.layout;
  const std::vector<std::uint8_t> use = map.usable();
  const auto value = [&](std::size_t k) { return use[k] ? map.windows[k].value : kNaN; };
  const double hx = 0.5 * l.spacing, hy = 0.5 * l.row_spacing;
  if (l.kind == LayoutKind::square) {
    plot::FieldMap fm(l.nx, l.ny, l.x0 - hx, l.x0 + (l.nx - 1) * l.spacing + hx, l.y0 - hy,
                      l.y0 + (l.ny - 1) * l.row_spacing + hy);
    for (std::size_t k = 0; k < map.windows.size(); ++k) fm.values[k] = value(k);
    return fm;
  }
  const int cols = 2 * l.nx + 1;
  plot::FieldMap fm(cols, l.ny, l.x0 - hx, l.x0 - hx + cols * hx, l.y0 - hy,
                    l.y0 + (l.ny - 1) * l.row_spacing + hy);
  std::fill(fm.values.begin(), fm.values.end(), kNaN);
  for (int j = 0; j < l.ny; ++j)
    for (int i = 0; i < l.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * l.nx + i;
      const int c = 2 * i + (j % 2 == l.shifted_parity ? 1 : 0);
      fm.values[static_cast<std::size_t>(j) * cols + c] = value(k);
      fm.values[static_cast<std::size_t>(j) * cols + c + 1] = value(k);
    }
  return fm;
}

}  // namespace

void write_map_png(const std::filesystem::path& path, const CoordinationMap& map,
                   const FractureSet* truth, const std::string& title) {
  plot::FieldMap fm = field_of(map);
  fm.title = title.empty() ? "coordination map" : title;
  fm.x_axis = plot::Axis{"x (mm)", 1e3};
  fm.y_axis = plot::Axis{"y (mm)", 1e3};
  fm.color.label = "coordination number";
  if (truth && truth->size() > 0) {
    plot::Polyline proto;
    for (const Fracture& f : truth->fractures) {
      for (const Vec2& p : f.points) {
        proto.x.push_back(p.x);
        proto.y.push_back(p.y);
      }
      proto.x.push_back(kNaN);
      proto.y.push_back(kNaN);
    }
    proto.color = plot::colors::black;
    proto.name = "true fractures";
    fm.overlays.polylines.push_back(std::move(proto));
  }
  fm.save_png(path.string());
}

void write_map_vti(const std::filesystem::path& path, const CoordinationMap& map) {
  const WindowLayout& l = map.layout;
  if (l.kind != LayoutKind::square)
    throw Error(fmt::format("{}: VTK image data needs a square window layout", path.string()));
  VtkImage img(static_cast<std::size_t>(l.nx), static_cast<std::size_t>(l.ny), l.x0, l.y0,
               l.spacing, l.spacing);
  std::vector<double> value = map.values(), porosity(map.windows.size());
  std::vector<std::int32_t> members(map.windows.size());
  std::vector<std::uint8_t> flag = map.flags;
  // VTK's ASCII readers cannot parse NaN: undefined windows (no member) are written as 0 and
  // marked by the kWindowEmpty bit of `flag`.
  for (double& v : value)
    if (!std::isfinite(v)) v = 0.0;
  for (std::size_t k = 0; k < map.windows.size(); ++k) {
    porosity[k] = map.windows[k].porosity;
    members[k] = static_cast<std::int32_t>(map.windows[k].members());
  }
  img.point_data.add("coordination", std::move(value));
  img.point_data.add("members", std::move(members));
  img.point_data.add("flag", std::move(flag));
  img.point_data.add("porosity", std::move(porosity));
  img.write(path);
}

}  // namespace demdfn
