#include "dfn_figures/network_figures.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "dfn/area_rings.hpp"
#include "dfn/intensity_grid.hpp"
#include "plot/field_map.hpp"
#include "plot/line_plot.hpp"
#include "plot/rose_diagram.hpp"
#include "plot/scene.hpp"
#include "plot/ternary_plot.hpp"

namespace demdfn {

namespace {

namespace fs = std::filesystem;

std::string titled(const std::string& what, const NetworkFigureOptions& o) {
  return o.name.empty() ? what : fmt::format("{}: {}", o.name, what);
}

// The area's outline and the traces as overlays (thin, so that nodes stay visible).
void draw_map(plot::Overlays& o, const FractureSet& traces, const std::optional<Domain>& area,
              plot::Rgb trace_color, double width) {
  if (area)
    for (const auto& part : polygon_parts(*area))
      for (const auto& ring : part) {
        plot::Polyline p;
        for (Vec2 q : ring) {
          p.x.push_back(q.x);
          p.y.push_back(q.y);
        }
        p.closed = true;
        p.color = plot::colors::reference;
        p.width = 2.0;
        o.polylines.push_back(p);
      }
  for (const Fracture& f : traces.fractures) {
    plot::Polyline p;
    for (Vec2 q : f.points) {
      p.x.push_back(q.x);
      p.y.push_back(q.y);
    }
    p.color = trace_color;
    p.width = width;
    o.polylines.push_back(std::move(p));
  }
  if (area && !o.polylines.empty()) o.polylines.front().name = "target area";
}

std::string network_map(const FractureSet& set, const DfnStatistics& st, const fs::path& dir,
                        const NetworkFigureOptions& opt) {
  const Topology& t = st.topology;
  plot::SceneImage s;
  s.title = titled("traces and nodes", opt);
  s.x_axis.label = fmt::format("x ({})", opt.unit);
  s.y_axis.label = fmt::format("y ({}){}", opt.unit, set.y_axis == YAxis::down ? ", down" : "");
  s.y_axis.reversed = set.y_axis == YAxis::down;
  draw_map(s.overlays, t.traces, t.area, plot::colors::black, 1.5);
  struct Class {
    NodeType type;
    plot::Marker marker;
    int color;
  };
  for (const Class& c :
       {Class{NodeType::I, plot::Marker::circle, 0}, Class{NodeType::Y, plot::Marker::triangle, 3},
        Class{NodeType::X, plot::Marker::diamond, 4}, Class{NodeType::E, plot::Marker::square, 2},
        Class{NodeType::V, plot::Marker::cross, 6}}) {
    plot::MarkerSet m;
    m.marker = c.marker;
    m.color = plot::palette_color(c.color);
    m.size = 9.0;
    for (const TopologyNode& n : t.nodes)
      if (n.type == c.type) {
        m.x.push_back(n.position.x);
        m.y.push_back(n.position.y);
      }
    if (m.x.empty()) continue;
    m.name = fmt::format("{} nodes ({})", to_string(c.type), m.x.size());
    s.overlays.markers.push_back(std::move(m));
  }
  const std::string file = (dir / "network.png").string();
  s.save_png(file, 1200, 1100);
  return file;
}

std::string rose(const DfnStatistics& st, bool by_length, const fs::path& dir,
                 const NetworkFigureOptions& opt) {
  plot::RoseDiagram r;
  const Histogram& h = st.orientation_histogram;
  r.edges_deg = h.edges;
  if (by_length)
    r.values = h.weights;
  else
    for (std::size_t c : h.counts) r.values.push_back(static_cast<double>(c));
  r.title = titled(by_length ? "orientations, length-weighted" : "orientations", opt);
  const double bin = h.edges.size() > 1 ? h.edges[1] - h.edges[0] : 180.0;
  r.subtitle =
      fmt::format("{} traces, {:g} deg bins, axial circular mean {:.1f} deg (sd {:.1f})",
                  st.length.count, bin, st.orientation_circular_mean, st.orientation_circular_sd);
  r.value_label = by_length ? fmt::format("trace length ({})", opt.unit) : "number of traces";
  r.color = by_length ? plot::palette_color(1) : plot::palette_color(0);
  const std::string file = (dir / (by_length ? "rose_length.png" : "rose_count.png")).string();
  r.save_png(file);
  return file;
}

// Lines of constant connections per branch C_B. Nodes (a = X, b = I, c = Y as proportions):
// C_B = 2 (3 Y + 4 X) / (I + 3 Y + 4 X), i.e. X (8 - 3 C) + Y (6 - 2 C) = C. Branches (a = CC,
// b = II, c = CI): C_B = 2 CC + CI.
std::vector<plot::TernaryCurve> connection_lines(bool nodes) {
  std::vector<plot::TernaryCurve> out;
  for (double c : {0.5, 1.0, 1.3, 1.5, 1.7, 1.9}) {
    plot::TernaryCurve k;
    k.label = fmt::format("C_B {:g}", c);
    for (int i = 0; i <= 50; ++i) {
      double a, b2, c2;  // a, and the two bottom components
      if (nodes) {
        const double y = i / 50.0;
        const double x = (c - y * (6.0 - 2.0 * c)) / (8.0 - 3.0 * c);
        a = x;
        c2 = y;
        b2 = 1.0 - x - y;
      } else {
        const double ci = i / 50.0;
        const double cc = 0.5 * (c - ci);
        a = cc;
        c2 = ci;
        b2 = 1.0 - cc - ci;
      }
      if (a < -1e-12 || b2 < -1e-12 || c2 < -1e-12) continue;
      k.a.push_back(std::max(a, 0.0));
      k.b.push_back(std::max(b2, 0.0));
      k.c.push_back(std::max(c2, 0.0));
    }
    if (k.a.size() >= 2) out.push_back(std::move(k));
  }
  return out;
}

std::string ternary_nodes(const DfnStatistics& st, const fs::path& dir,
                          const NetworkFigureOptions& opt) {
  const Topology& t = st.topology;
  plot::TernaryPlot p;
  p.title = titled("node classes", opt);
  p.subtitle = fmt::format("I {}, Y {}, X {} (E {} and V {} not plotted); C_B = {:.2f}", t.i_nodes,
                           t.y_nodes, t.x_nodes, t.e_nodes, t.v_nodes, t.connections_per_branch);
  p.corners = {"X", "I", "Y"};
  p.curves = connection_lines(true);
  if (t.i_nodes + t.y_nodes + t.x_nodes > 0)
    p.points.push_back({static_cast<double>(t.x_nodes), static_cast<double>(t.i_nodes),
                        static_cast<double>(t.y_nodes), opt.name, 1, plot::Marker::circle, 18.0});
  const std::string file = (dir / "ternary_nodes.png").string();
  p.save_png(file);
  return file;
}

std::string ternary_branches(const DfnStatistics& st, const fs::path& dir,
                             const NetworkFigureOptions& opt) {
  const Topology& t = st.topology;
  auto n = [&](BranchType b) {
    return static_cast<double>(t.branch_counts[static_cast<std::size_t>(b)]);
  };
  plot::TernaryPlot p;
  p.title = titled("branch classes", opt);
  p.subtitle = fmt::format("C-C {}, C-I {}, I-I {} (C-E {}, I-E {}, E-E {} not plotted)",
                           n(BranchType::CC), n(BranchType::CI), n(BranchType::II),
                           n(BranchType::CE), n(BranchType::IE), n(BranchType::EE));
  p.corners = {"C - C", "I - I", "C - I"};
  p.curves = connection_lines(false);
  if (n(BranchType::CC) + n(BranchType::II) + n(BranchType::CI) > 0)
    p.points.push_back({n(BranchType::CC), n(BranchType::II), n(BranchType::CI), opt.name, 1,
                        plot::Marker::circle, 18.0});
  const std::string file = (dir / "ternary_branches.png").string();
  p.save_png(file);
  return file;
}

// Complementary cumulative number per unit area, with the models above the cut-off.
std::string length_figure(std::vector<double> lengths, const std::optional<LengthFits>& fit,
                          double area, const std::string& what, const fs::path& dir,
                          const NetworkFigureOptions& opt) {
  std::sort(lengths.begin(), lengths.end());
  plot::LinePlot lp;
  lp.title = titled(what + " lengths", opt);
  lp.x_axis = {fmt::format("{} length ({})", what, opt.unit)};
  lp.y_axis = {fmt::format("complementary cumulative number / area (1/{}^2)", opt.unit)};
  lp.x_axis.log = lp.y_axis.log = true;
  std::vector<double> x, y;
  const double n = static_cast<double>(lengths.size());
  for (std::size_t k = 0; k < lengths.size(); ++k) {
    x.push_back(lengths[k]);
    y.push_back((n - static_cast<double>(k)) / area);
  }
  auto& data = lp.add(fmt::format("{} {}s", lengths.size(), what), x, y, plot::LineStyle::markers);
  data.color = 6;
  data.marker_size = 6.0;
  if (fit) {
    const double scale = static_cast<double>(fit->tail) / area;
    auto model = [&](const std::string& name, auto ccdf, int color) {
      std::vector<double> mx, my;
      const double lo = std::log10(fit->x_min), hi = std::log10(lengths.back());
      for (int k = 0; k <= 80; ++k) {
        const double v = std::pow(10.0, lo + (hi - lo) * k / 80.0);
        mx.push_back(v);
        my.push_back(scale * ccdf(v));
      }
      lp.add(name, mx, my).color = color;
    };
    model(
        fmt::format("power law: alpha {:.2f} +- {:.2f}, D {:.2f}", fit->power_law.alpha,
                    fit->power_law.sigma, fit->power_law.ks_distance),
        [&](double v) { return fit->power_law_ccdf(v); }, 0);
    model(
        fmt::format("lognormal: mu {:.2f}, sigma {:.2f}, D {:.2f}", fit->lognormal.mu,
                    fit->lognormal.sigma, fit->lognormal.ks_distance),
        [&](double v) { return fit->lognormal_ccdf(v); }, 1);
    model(
        fmt::format("exponential: lambda {:.3g}, D {:.2f}", fit->exponential.lambda,
                    fit->exponential.ks_distance),
        [&](double v) { return fit->exponential_ccdf(v); }, 2);
    lp.add_vertical_line(fit->x_min, fmt::format("cut-off {:.3g} ({:.0f} % below)", fit->x_min,
                                                 100.0 * fit->cut_fraction));
  }
  lp.legend = plot::LegendPlace::lower_left;
  const std::string file = (dir / (what + "_lengths.png")).string();
  lp.save_png(file, 1200, 850);
  return file;
}

std::string p21_map(const DfnStatistics& st, const fs::path& dir, const NetworkFigureOptions& opt,
                    bool y_down) {
  const Topology& t = st.topology;
  const Domain area = t.area ? *t.area : st.area;
  const IntensityGrid g = p21_grid(t.traces, area, opt.p21_cells);
  plot::FieldMap m(g.nx, g.ny, g.x0, g.x0 + g.nx * g.cell, g.y0, g.y0 + g.ny * g.cell);
  m.values = g.p21;
  m.title = titled(
      fmt::format("P21 in {:.3g} {} cells (mean {:.3g} 1/{})", g.cell, opt.unit, st.p21, opt.unit),
      opt);
  m.x_axis.label = fmt::format("x ({})", opt.unit);
  m.y_axis.label = fmt::format("y ({}){}", opt.unit, y_down ? ", down" : "");
  m.y_axis.reversed = y_down;
  m.color.label = fmt::format("P21 (1/{})", opt.unit);
  m.color.min = 0.0;
  draw_map(m.overlays, t.traces, t.area, plot::rgb_hex(0x303030), 1.0);
  const std::string file = (dir / "p21_map.png").string();
  m.save_png(file, 1200, 1000);
  return file;
}

}  // namespace

std::vector<std::string> write_network_figures(const FractureSet& set, const DfnStatistics& st,
                                               const std::string& folder,
                                               const NetworkFigureOptions& opt) {
  const fs::path dir(folder);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the folder: {}", folder, ec.message()));
  std::vector<std::string> files;
  files.push_back(network_map(set, st, dir, opt));
  files.push_back(rose(st, false, dir, opt));
  files.push_back(rose(st, true, dir, opt));
  files.push_back(ternary_nodes(st, dir, opt));
  files.push_back(ternary_branches(st, dir, opt));
  const double area = st.area.area();
  std::vector<double> tl, bl;
  for (const Fracture& f : st.topology.traces.fractures) tl.push_back(f.length());
  for (const TopologyBranch& b : st.topology.branches) bl.push_back(b.length);
  if (!tl.empty()) files.push_back(length_figure(tl, st.trace_length_fit, area, "trace", dir, opt));
  if (!bl.empty())
    files.push_back(length_figure(bl, st.branch_length_fit, area, "branch", dir, opt));
  files.push_back(p21_map(st, dir, opt, set.y_axis == YAxis::down));
  return files;
}

}  // namespace demdfn
