// demdfn.Domain and demdfn.FractureSet: fracture networks generated from [[dfn]] entries (the
// config descriptors read them), read and written in every format of dfn/fracture_io.hpp,
// transformed, measured (dfn/statistics.hpp) and coupled into a model.
#include <fmt/core.h>

#include "bindings.hpp"
#include "config/dfn_spec_file.hpp"
#include "core/error.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/fracture_io.hpp"
#include "dfn/statistics.hpp"
#include "dfn/statistics_report.hpp"
#include "dfn/transform.hpp"
#include "imaging/image_dfn_source.hpp"

namespace demdfn::python {
namespace {

std::vector<Vec2> points_of(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                            const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(fmt::format("{}: expected an (n, 2) array of points", what));
  std::vector<Vec2> points;
  for (py::ssize_t k = 0; k < a.shape(0); ++k) points.push_back({a.at(k, 0), a.at(k, 1)});
  return points;
}

py::array points_array(const std::vector<Vec2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < points.size(); ++k) {
    w(k, 0) = points[k].x;
    w(k, 1) = points[k].y;
  }
  return a;
}

// The domain as the [domain] table of a spec file reads it.
ConfigValue domain_tree(const Domain& d) {
  ConfigValue t = ConfigValue::table();
  ConfigValue numbers = ConfigValue::array();
  if (d.shape == Domain::Shape::circle) {
    for (double v : {d.centre.x, d.centre.y, d.radius}) numbers.items.push_back(ConfigValue::of(v));
    t.set("circle", numbers);
  } else if (d.shape == Domain::Shape::rectangle) {
    for (double v : {d.x0, d.y0, d.x1, d.y1}) numbers.items.push_back(ConfigValue::of(v));
    t.set("rectangle", numbers);
  } else {
    throw Error("generate: a polygon domain is not supported; give a rectangle or a circle");
  }
  return t;
}

FractureSet generate(const py::object& entries, const Domain& domain, const py::object& seed) {
  const std::string source = "<generate>";
  ConfigValue root = ConfigValue::table();
  root.set("domain", domain_tree(domain));
  ConfigValue list = ConfigValue::array();
  if (py::isinstance<py::dict>(entries)) {
    list.items.push_back(tree_of(entries, source, "dfn[0]"));
  } else {
    std::size_t k = 0;
    for (const py::handle e : entries)
      list.items.push_back(tree_of(e, source, fmt::format("dfn[{}]", k++)));
  }
  root.set("dfn", list);
  DfnSpecFile file = dfn_spec_document(root, source);
  if (!seed.is_none()) {  // as `dfn generate --seed`: one seed per Baecher entry
    std::uint64_t k = 0;
    for (DfnSpec& s : file.entries)
      if (s.kind == DfnSpec::Kind::baecher) s.baecher.seed = seed.cast<std::uint64_t>() + k++;
  }
  const ImageFractureBuilder images = [](const DfnSpec& spec, const Domain& d) {
    return extract_image_entry(spec.image, d).result.dfn;
  };
  py::gil_scoped_release release;
  return build_fractures(file.entries, domain, images);
}

std::optional<FractureFormat> format_of(const py::object& format) {
  if (format.is_none()) return std::nullopt;
  return parse_fracture_format(format.cast<std::string>());
}

py::dict report_dict(const ImportReport& r) {
  py::dict d;
  d["source"] = r.source;
  d["format"] = std::string(to_string(r.format));
  d["records"] = r.records;
  d["fractures"] = r.fractures;
  d["segments"] = r.segments;
  d["skipped"] = r.skipped;
  d["null_geometries"] = r.null_geometries;
  d["duplicate_points_removed"] = r.duplicate_points_removed;
  d["skipped_reasons"] = r.skipped_reasons;
  d["outliers"] = r.outliers;
  d["crs"] = r.crs ? py::object(py::str(r.crs->describe())) : py::object(py::none());
  return d;
}

py::tuple import_fractures(const py::object& path, const py::object& format, bool skip_invalid,
                           const std::string& layer) {
  ImportOptions options;
  options.skip_invalid = skip_invalid;
  options.layer = layer;
  ImportReport report;
  const std::string file = py::str(path);
  const auto fmt = format_of(format);
  FractureSet set;
  {
    py::gil_scoped_release release;
    set = read_fractures(file, fmt, options, &report);
  }
  return py::make_tuple(std::move(set), report_dict(report));
}

FractureSet from_segments(const py::array_t<double, py::array::c_style | py::array::forcecast>& s,
                          const std::optional<Domain>& domain) {
  if (s.ndim() != 2 || s.shape(1) != 4)
    throw py::value_error("from_segments: expected an (n, 4) array of x1, y1, x2, y2");
  FractureSet set;
  for (py::ssize_t k = 0; k < s.shape(0); ++k) {
    Fracture f;
    f.id = k;
    f.points = {{s.at(k, 0), s.at(k, 1)}, {s.at(k, 2), s.at(k, 3)}};
    set.fractures.push_back(std::move(f));
  }
  set.domain = domain;
  set.validate("from_segments");
  return set;
}

// Every segment of every fracture: (n, 4) x1, y1, x2, y2 and the fracture index of each row.
py::tuple segments(const FractureSet& set) {
  std::vector<double> xy;
  std::vector<std::int64_t> owner;
  for (std::size_t f = 0; f < set.fractures.size(); ++f) {
    const auto& p = set.fractures[f].points;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      xy.insert(xy.end(), {p[k].x, p[k].y, p[k + 1].x, p[k + 1].y});
      owner.push_back(static_cast<std::int64_t>(f));
    }
  }
  py::array_t<double> a({static_cast<py::ssize_t>(owner.size()), py::ssize_t{4}});
  std::copy(xy.begin(), xy.end(), a.mutable_data());
  return py::make_tuple(a, copy_of(owner));
}

py::object statistics(const FractureSet& set, const std::optional<Domain>& area,
                      std::size_t length_bins, std::size_t orientation_bins, double node_tolerance,
                      bool chain, bool topology) {
  StatisticsOptions o;
  o.area = area;
  o.length_bins = length_bins;
  o.orientation_bins = orientation_bins;
  o.node_tolerance = node_tolerance;
  o.chain = chain;
  o.topology = topology;
  std::string json;
  {
    py::gil_scoped_release release;
    json = statistics_json(compute_statistics(set, o), {});
  }
  return python_of_json(json);
}

FractureSet transformed(const FractureSet& set, bool flip_y, const std::optional<double>& scale,
                        const std::optional<std::array<double, 2>>& fit,
                        const std::array<double, 2>& offset) {
  CoordinateTransform t;
  t.flip_y = flip_y;
  t.scale = scale;
  t.fit = fit;
  t.offset = {offset[0], offset[1]};
  return transform_fractures(set, t);
}

py::dict coupling_dict(const CouplingReport& r) {
  std::vector<std::int64_t> ids;
  std::vector<std::size_t> removed, joint_contacts, joint_particles;
  for (const FractureCoupling& f : r.fractures) {
    ids.push_back(f.id);
    removed.push_back(f.removed_links);
    joint_contacts.push_back(f.joint_contacts);
    joint_particles.push_back(f.joint_particles);
  }
  py::dict d;
  d["removed_links"] = r.removed_links;
  d["joint_contact_pairs"] = r.joint_contact_pairs;
  d["joint_particles"] = r.joint_particles.size();
  d["links_tested"] = r.links_tested;
  d["per_fracture"] =
      py::dict(py::arg("id") = copy_of(ids), py::arg("removed_links") = copy_of(removed),
               py::arg("joint_contacts") = copy_of(joint_contacts),
               py::arg("joint_particles") = copy_of(joint_particles));
  return d;
}

}  // namespace

void bind_fractures(py::module_& m) {
  py::class_<Domain>(m, "Domain",
                     "A region: a rectangle, a circle or a polygon with holes (a GIS target "
                     "area); coordinates in m.")
      .def_static("rectangle", &Domain::rectangle, py::arg("x0"), py::arg("y0"), py::arg("x1"),
                  py::arg("y1"), "The rectangle [x0, x1] x [y0, y1].")
      .def_static(
          "circle",
          [](double cx, double cy, double r) {
            return Domain::circle({cx, cy}, r);
          },
          py::arg("cx"), py::arg("cy"), py::arg("r"), "The circle of centre (cx, cy), radius r.")
      .def_static(
          "polygon",
          [](const std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>>&
                 rings) {
            std::vector<std::vector<Vec2>> r;
            for (const auto& ring : rings) r.push_back(points_of(ring, "Domain.polygon"));
            return Domain::polygon(std::move(r));
          },
          py::arg("rings"),
          "A polygon from rings ((n, 2) arrays; a ring inside another is a hole).")
      .def_property_readonly(
          "shape",
          [](const Domain& d) {
            return d.shape == Domain::Shape::circle      ? "circle"
                   : d.shape == Domain::Shape::rectangle ? "rectangle"
                                                         : "polygon";
          },
          "'rectangle', 'circle' or 'polygon'.")
      .def_property_readonly("area", &Domain::area, "Area, m^2.")
      .def_property_readonly(
          "bounds",
          [](const Domain& d) {
            const Box b = d.bounds();
            return py::make_tuple(b.x0, b.y0, b.x1, b.y1);
          },
          "(x0, y0, x1, y1) of the bounding box.")
      .def_property_readonly(
          "centre", [](const Domain& d) { return py::make_tuple(d.centre.x, d.centre.y); },
          "Centre of a circle.")
      .def_readonly("radius", &Domain::radius, "Radius of a circle, m.")
      .def_property_readonly(
          "rings",
          [](const Domain& d) {
            py::list rings;
            for (const auto& r : d.rings) rings.append(points_array(r));
            return rings;
          },
          "A polygon's rings as (n, 2) arrays.")
      .def(
          "contains",
          [](const Domain& d, double x, double y) {
            return d.contains({x, y});
          },
          py::arg("x"), py::arg("y"), "Whether the point lies in the closed region.")
      .def("__repr__", [](const Domain& d) { return "<demdfn.Domain " + d.describe() + ">"; });

  py::class_<FractureSet>(m, "FractureSet", R"(A fracture network: polylines with ids and sets.

Make one with FractureSet.generate (from [[dfn]] entries as dicts), FractureSet.read /
demdfn.import_fractures (csv, fracpaq, geojson, json, shapefile, geopackage, any OGR source) or
FractureSet.from_segments; write it with write() in any of those formats or vtp. Arrays
(segments, lengths, points) are copies.)")
      .def(py::init<>(), "An empty set.")
      .def_static("generate", &generate, py::arg("entries"), py::arg("domain"),
                  py::arg("seed") = py::none(),
                  "Fractures of [[dfn]] entries (a dict or a list of dicts, keys as in "
                  "docs/dfn.md: {'kind': 'single', 'length': 0.03, 'dip': 30}, 'baecher', "
                  "'double', 'file', 'image') in `domain`; bad keys raise demdfn.ConfigError. "
                  "`seed`: as `dfn generate --seed` (Baecher entries).")
      .def_static(
          "read",
          [](const py::object& path, const py::object& format, bool skip_invalid,
             const std::string& layer) {
            return import_fractures(path, format, skip_invalid, layer)[0].cast<FractureSet>();
          },
          py::arg("path"), py::arg("format") = py::none(), py::arg("skip_invalid") = false,
          py::arg("layer") = "",
          "Reads a file (format from the extension unless given); a malformed record raises "
          "demdfn.Error naming the file, line or feature.")
      .def_static("from_segments", &from_segments, py::arg("segments"),
                  py::arg("domain") = py::none(),
                  "One straight fracture per row of an (n, 4) array x1, y1, x2, y2.")
      .def(
          "write",
          [](const FractureSet& s, const py::object& path, const py::object& format) {
            write_fractures(s, py::str(path), format_of(format));
          },
          py::arg("path"), py::arg("format") = py::none(),
          "Writes a file (format from the extension unless given: .csv, .txt, .geojson, "
          ".json, .vtp, .shp, .gpkg).")
      .def(
          "to_text",
          [](const FractureSet& s, const std::string& format) {
            return format_fractures(s, parse_fracture_format(format));
          },
          py::arg("format"), "The set as text in a text format (csv, fracpaq, geojson, json, vtp).")
      .def("__len__", &FractureSet::size)
      .def_property_readonly("segment_count", &FractureSet::segment_count, "Segments in all.")
      .def_property_readonly("total_length", &FractureSet::total_length, "Sum of lengths, m.")
      .def_readwrite("domain", &FractureSet::domain, "The mapped or generated region, or None.")
      .def_property_readonly(
          "crs",
          [](const FractureSet& s) {
            return s.crs ? py::object(py::str(s.crs->describe())) : py::object(py::none());
          },
          "The map's CRS as text, None without one.")
      .def("segments", &segments,
           "(segments, fracture): an (n, 4) array x1, y1, x2, y2 of every segment and the index "
           "of its fracture.")
      .def(
          "points",
          [](const FractureSet& s, std::size_t k) {
            if (k >= s.size()) throw py::index_error("no fracture " + std::to_string(k));
            return points_array(s.fractures[k].points);
          },
          py::arg("k"), "The polyline of fracture k as an (n, 2) array.")
      .def_property_readonly(
          "ids",
          [](const FractureSet& s) {
            std::vector<std::int64_t> v;
            for (const Fracture& f : s.fractures) v.push_back(f.id);
            return copy_of(v);
          },
          "Fracture ids (int64).")
      .def_property_readonly(
          "sets",
          [](const FractureSet& s) {
            std::vector<std::int32_t> v;
            for (const Fracture& f : s.fractures) v.push_back(f.set);
            return copy_of(v);
          },
          "Set ids (int32).")
      .def_property_readonly(
          "lengths",
          [](const FractureSet& s) {
            std::vector<double> v;
            for (const Fracture& f : s.fractures) v.push_back(f.length());
            return copy_of(v);
          },
          "Polyline lengths, m.")
      .def_property_readonly(
          "orientations",
          [](const FractureSet& s) {
            std::vector<double> v;
            for (const Fracture& f : s.fractures) v.push_back(f.orientation_deg());
            return copy_of(v);
          },
          "Axial orientation of each chord, degrees in [0, 180).")
      .def("statistics", &statistics, py::arg("area") = py::none(),
           py::arg("length_bins") = StatisticsOptions{}.length_bins,
           py::arg("orientation_bins") = StatisticsOptions{}.orientation_bins,
           py::arg("node_tolerance") = StatisticsOptions{}.node_tolerance,
           py::arg("chain") = StatisticsOptions{}.chain,
           py::arg("topology") = StatisticsOptions{}.topology,
           "Count, P20, P21, length and orientation distributions and the topology (I/Y/X "
           "nodes, branches) inside `area` (default: the set's domain), as `demdfn dfn stats "
           "--json` writes them: a dict.")
      .def("transformed", &transformed, py::arg("flip_y") = false, py::arg("scale") = py::none(),
           py::arg("fit") = py::none(), py::arg("offset") = std::array<double, 2>{0.0, 0.0},
           "A copy mirrored in y (image maps), scaled (or fitted to (W, H)) and shifted, as "
           "`demdfn dfn import` does.")
      .def("__repr__", [](const FractureSet& s) {
        return fmt::format("<demdfn.FractureSet: {} fractures, total length {:.6g} m>", s.size(),
                           s.total_length());
      });

  m.def("import_fractures", &import_fractures, py::arg("path"), py::arg("format") = py::none(),
        py::arg("skip_invalid") = false, py::arg("layer") = "",
        "(FractureSet, report): a file read as FractureSet.read does, with the import report "
        "(records, skipped records and why, outliers, CRS) as a dict.");

  auto model = py::reinterpret_borrow<py::class_<PyModel>>(m.attr("Model"));
  model.def(
      "couple",
      [](PyModel& p, const FractureSet& set) {
        CouplingReport r;
        {
          py::gil_scoped_release release;
          r = couple_fractures(p.model(), set, CouplingOptions{});
        }
        return coupling_dict(r);
      },
      py::arg("fractures"),
      "Inserts a fracture set into the model (removes the links it crosses, marks joint "
      "pairs), as [[dfn]] entries are inserted at build; returns what it removed (a dict). "
      "The config does not record it: give fractures as [[dfn]] entries for a run that "
      "checkpoints.");
  model.def_property_readonly(
      "fractures", [](PyModel& p) { return p.state().fractures; },
      "The fracture set of the config's [[dfn]] entries (a copy).");
  model.def_property_readonly(
      "coupling", [](PyModel& p) { return coupling_dict(p.state().coupling); },
      "What inserting the [[dfn]] entries removed (a dict).");
}

}  // namespace demdfn::python
