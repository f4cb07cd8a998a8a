// Measurements on a demdfn.Model (measure/, inversion/): contact counts, global coordination
// numbers, single windows, coordination maps as 2D numpy arrays with their grid, map inversion
// and window sweeps, the lab test's results, and the paper's studies (study/).
#include <fmt/core.h>
#include <signal.h>

#include <atomic>

#include "bindings.hpp"
#include "config/config_parser.hpp"
#include "config/config_schema.hpp"
#include "dfn/placements.hpp"
#include "inversion/crack_matching.hpp"
#include "inversion/stage_measurement.hpp"
#include "inversion/window_sweep.hpp"
#include "measure/coordination.hpp"
#include "measure/window.hpp"
#include "output/lab_outputs.hpp"
#include "output/measure_params.hpp"
#include "output/sweep_outputs.hpp"
#include "study/study.hpp"
#include "study/study_kind.hpp"
#include "study/study_plan.hpp"

namespace demdfn::python {
namespace {

CountRule rule_of(const std::string& name) {
  const auto r = count_rule_from_name(name);
  if (!r) throw py::value_error(fmt::format("unknown count rule '{}'", name));
  return *r;
}

CoordinationForm form_of(const std::string& name) {
  const auto f = coordination_form_from_name(name);
  if (!f)
    throw py::value_error(fmt::format("unknown coordination form '{}' (itasca, thornton)", name));
  return *f;
}

py::object optional(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::none());
}

py::dict tally_dict(const CoordinationTally& t) {
  return py::dict(py::arg("particles") = t.particles, py::arg("contact_sum") = t.contact_sum,
                  py::arg("one_contact") = t.one_contact, py::arg("no_contact") = t.no_contact,
                  py::arg("itasca") = optional(t.itasca()),
                  py::arg("thornton") = optional(t.thornton()));
}

// The model's [measure] parameters with `overrides` (a dict of [measure] keys) laid over them,
// each key checked by its descriptor as in a config (the rules tying [measure] to a [test]
// are for runs: a script measures any model).
MeasureParams measure_params(const PyModel& m, const py::object& overrides) {
  if (overrides.is_none()) return m.state().config.measure;
  py::dict layer;
  layer["measure"] = overrides;
  Config config = m.state().config;
  KeyLocations locations;
  apply_config_layer(config, tree_of(layer, "<measure>", ""), "<measure>", &locations);
  const KeyChecker checker("<measure>", &locations);
  for (const ConfigSection& section : config_sections())
    if (section.info.path == "measure") section.check(config, checker);
  return config.measure;
}

// One map (StageMeasurement): the grid, the windows, the Mauldon estimates and the inversion.
struct PyMap {
  StageMeasurement m;
};

template <class F>
py::array grid(const CoordinationMap& map, F value) {
  const auto& L = map.layout;
  py::array_t<double> a({static_cast<py::ssize_t>(L.ny), static_cast<py::ssize_t>(L.nx)});
  double* out = a.mutable_data();
  for (std::size_t k = 0; k < L.size(); ++k) out[k] = value(k);
  return a;
}

PyMap coordination_map(PyModel& p, const py::object& ratio, const py::object& radius,
                       const py::object& truth_value, bool invert, const py::object& overrides) {
  const MeasureParams params = measure_params(p, overrides);
  const Model& model = p.model();
  const double mean_r = model.mean_radius();
  WindowLayoutOptions layout;
  if (!radius.is_none()) {
    layout = map_layout(params, 1.0, mean_r);
    layout.radius = radius.cast<double>();
    layout.spacing = params.spacing_factor * layout.radius;
  } else {
    const double r = ratio.is_none()
                         ? (params.window_ratios.empty() ? 1.0 : params.window_ratios.front())
                         : ratio.cast<double>();
    layout = map_layout(params, r, mean_r);
  }
  const FractureSet truth =
      truth_value.is_none() ? p.state().fractures : truth_value.cast<FractureSet>();
  SweepOptions sweep = sweep_options(params, mean_r);
  if (!(sweep.inversion.particle_radius > 0.0)) sweep.inversion.particle_radius = mean_r;
  StageParts parts;
  const bool has_truth = !truth.fractures.empty();
  parts.truth = has_truth ? &truth : nullptr;
  parts.inversion = invert && has_truth ? &sweep.inversion : nullptr;
  if (invert && !has_truth)
    throw py::value_error("invert: no true fractures (give truth= or a model with [[dfn]])");
  py::gil_scoped_release release;
  const WindowMeasurer measurer(model, sweep.window);
  const Domain sample = packed_domain(model, p.state().sample_domain());
  return PyMap{measure_stage(measurer, sample, layout, parts)};
}

struct PySweep {
  SweepResult result;
};

PySweep window_sweep(PyModel& p, const py::object& truth_value, const py::object& overrides) {
  const MeasureParams params = measure_params(p, overrides);
  const FractureSet truth =
      truth_value.is_none() ? p.state().fractures : truth_value.cast<FractureSet>();
  if (truth.fractures.empty())
    throw py::value_error("window_sweep: no true fractures (give truth= or a model with [[dfn]])");
  const Model& model = p.model();
  py::gil_scoped_release release;
  const Domain sample = packed_domain(model, p.state().sample_domain());
  return PySweep{
      run_window_sweep(model, sample, truth, sweep_options(params, model.mean_radius()))};
}

// SIGINT during a study: the model queue polls this flag (its workers cannot run Python).
std::atomic<bool> study_interrupted{false};
extern "C" void on_study_sigint(int) {
  study_interrupted = true;
}

py::dict run_study(const std::string& name, const py::object& out, bool quick, int jobs,
                   const std::vector<double>& lengths, const std::vector<double>& dips,
                   const std::vector<std::string>& arrangements, const py::object& config,
                   std::size_t realisations, const std::string& image, const std::string& traces,
                   bool progress) {
  std::vector<StudyKind> kinds;
  if (name == "paper") {
    kinds = paper_studies();
  } else if (const auto k = study_kind_from_name(name)) {
    kinds = {*k};
  } else {
    throw py::value_error(fmt::format(
        "unknown study '{}' (single-crack, double-crack, case-1, case-2, paper)", name));
  }
  StudySettings s;
  s.quick = quick;
  s.lengths = lengths;
  s.dips = dips;
  for (const std::string& a : arrangements) s.arrangements.push_back(parse_double_arrangement(a));
  s.realisations = realisations;
  if (!config.is_none()) {
    ConfigLayer layer;
    layer.tree = tree_of(config, "<study config>", "");
    layer.source = "<study config>";
    s.overrides.push_back(std::move(layer));
  }
  (kinds.size() == 1 && kinds.front() == StudyKind::case_1 ? s.case_1 : s.case_2).traces = traces;
  s.case_1.image = image;
  StudyRunOptions options;
  options.jobs = jobs;
  options.progress = progress;
  study_interrupted = false;
  options.stop_requested = [] { return study_interrupted.load(); };
  const std::string folder = py::str(out);
  StudyRunResult r;
  {
    py::gil_scoped_release release;
    struct sigaction action {
    }, previous{};
    action.sa_handler = on_study_sigint;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous);
    try {
      r = run_studies(kinds, s, folder, options);
    } catch (...) {
      sigaction(SIGINT, &previous, nullptr);
      throw;
    }
    sigaction(SIGINT, &previous, nullptr);
  }
  if (study_interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return py::dict(py::arg("stopped") = r.stopped, py::arg("models") = r.models,
                  py::arg("failed") = r.failed, py::arg("wall_seconds") = r.wall_seconds,
                  py::arg("out") = folder);
}

}  // namespace

void bind_measurement(py::module_& m) {
  py::class_<PyMap>(m, "CoordinationMap",
                    R"(A coordination map: one grid of circular windows on a model state.

Arrays are (ny, nx) copies in row-major layout order (row j, column i): values (NaN where no
particle), members, flags (1 cut by the boundary, 2 empty), porosity, and the centres x, y of
each window (a hexagonal grid shifts every other row). `extent` suits matplotlib's imshow
(origin='lower') for square grids. `inversion` is the crack inversion (a dict as
window_sweep.json's maps) when asked for.)")
      .def_property_readonly(
          "values",
          [](const PyMap& p) {
            const auto v = p.m.map.values();
            return grid(p.m.map, [&](std::size_t k) { return v[k]; });
          },
          "Coordination value per window.")
      .def_property_readonly(
          "members",
          [](const PyMap& p) {
            return grid(p.m.map,
                        [&](std::size_t k) { return double(p.m.map.windows[k].members()); });
          },
          "Particles per window.")
      .def_property_readonly(
          "porosity",
          [](const PyMap& p) {
            return grid(p.m.map, [&](std::size_t k) { return p.m.map.windows[k].porosity; });
          },
          "Porosity per window.")
      .def_property_readonly(
          "flags",
          [](const PyMap& p) {
            return grid(p.m.map, [&](std::size_t k) { return double(p.m.map.flags[k]); });
          },
          "Flags per window: 1 cut by the boundary, 2 no member.")
      .def_property_readonly(
          "usable",
          [](const PyMap& p) {
            const auto u = p.m.map.usable();
            return grid(p.m.map, [&](std::size_t k) { return double(u[k]); });
          },
          "1 where a window takes part in crack detection.")
      .def_property_readonly(
          "x",
          [](const PyMap& p) {
            return grid(p.m.map, [&](std::size_t k) { return p.m.map.layout.centre(k).x; });
          },
          "Window centres, x (m).")
      .def_property_readonly(
          "y",
          [](const PyMap& p) {
            return grid(p.m.map, [&](std::size_t k) { return p.m.map.layout.centre(k).y; });
          },
          "Window centres, y (m).")
      .def_property_readonly(
          "shape",
          [](const PyMap& p) { return py::make_tuple(p.m.map.layout.ny, p.m.map.layout.nx); },
          "(ny, nx).")
      .def_property_readonly(
          "radius", [](const PyMap& p) { return p.m.map.layout.radius; }, "Window radius R_w, m.")
      .def_property_readonly(
          "spacing", [](const PyMap& p) { return p.m.map.layout.spacing; },
          "Centre spacing within a row, m.")
      .def_property_readonly(
          "row_spacing", [](const PyMap& p) { return p.m.map.layout.row_spacing; },
          "Spacing of the rows, m.")
      .def_property_readonly(
          "layout", [](const PyMap& p) { return std::string(to_string(p.m.map.layout.kind)); },
          "'square' or 'hexagonal'.")
      .def_property_readonly(
          "extent",
          [](const PyMap& p) {
            const WindowLayout& L = p.m.map.layout;
            return py::make_tuple(L.x0 - 0.5 * L.spacing, L.x0 + (L.nx - 0.5) * L.spacing,
                                  L.y0 - 0.5 * L.row_spacing, L.y0 + (L.ny - 0.5) * L.row_spacing);
          },
          "(x0, x1, y0, y1) of the cells around the centres, for imshow.")
      .def_property_readonly(
          "inversion",
          [](const PyMap& p) {
            return p.m.inversion ? python_of_json(inversion_json(p.m.inversion->result).dump())
                                 : py::object(py::none());
          },
          "The map's crack inversion against the true DFN (dict: dfn_relative_length_error, "
          "cracks, fractures, ...), or None.")
      .def("__repr__", [](const PyMap& p) {
        return fmt::format("<demdfn.CoordinationMap {}x{} windows, R_w = {:.4g} m>",
                           p.m.map.layout.ny, p.m.map.layout.nx, p.m.map.layout.radius);
      });

  py::class_<PySweep>(m, "WindowSweep",
                      R"(A window sweep: one state measured with a list of window sizes R_w/2R,
each on K grid phases, every map inverted against the true DFN. ratios, errors (the mean curve),
draws (K errors per size) and radii are numpy copies; optimal is both criteria's choice;
to_dict() is window_sweep.json.)")
      .def_property_readonly(
          "ratios", [](const PySweep& s) { return copy_of(s.result.ratios()); },
          "R_w / 2R per window size.")
      .def_property_readonly(
          "errors", [](const PySweep& s) { return copy_of(s.result.errors()); },
          "Mean DFN relative length error per window size.")
      .def_property_readonly(
          "draws",
          [](const PySweep& s) {
            py::list l;
            for (const auto& d : s.result.draws()) l.append(copy_of(d));
            return l;
          },
          "Per window size, the error of each grid phase.")
      .def_property_readonly(
          "radii",
          [](const PySweep& s) {
            std::vector<double> r;
            for (const SweepPoint& p : s.result.points) r.push_back(p.radius);
            return copy_of(r);
          },
          "R_w per window size, m.")
      .def_property_readonly(
          "mean_radius", [](const PySweep& s) { return s.result.mean_radius; },
          "Mean particle radius R, m.")
      .def_property_readonly(
          "optimal",
          [](const PySweep& s) {
            const auto ratios = s.result.ratios();
            const OptimalWindow& o = s.result.optimal;
            return py::dict(py::arg("tolerance_ratio") = ratios.at(o.tolerance_index),
                            py::arg("knee_ratio") = ratios.at(o.knee_index),
                            py::arg("tolerance_index") = o.tolerance_index,
                            py::arg("knee_index") = o.knee_index);
          },
          "The optimal window by both criteria (docs/coordination.md).")
      .def(
          "to_dict", [](const PySweep& s) { return python_of_json(sweep_json(s.result).dump()); },
          "Everything window_sweep.json holds.");

  auto model = py::reinterpret_borrow<py::class_<PyModel>>(m.attr("Model"));
  model.def(
      "coordination",
      [](PyModel& p, const std::string& rule) {
        return tally_dict(global_coordination(p.model(), rule_of(rule)));
      },
      py::arg("rule") = to_string(MeasureParams{}.rule),
      "Global coordination numbers: {particles, contact_sum, one_contact, no_contact, itasca, "
      "thornton} (None where undefined).");
  model.def(
      "window",
      [](PyModel& p, double x, double y, double radius, const std::string& rule,
         const std::string& form) {
        const WindowMeasurer measurer(p.model(), WindowOptions{rule_of(rule), form_of(form)});
        const WindowMeasurement w = measurer.measure({{x, y}, radius});
        return py::dict(
            py::arg("value") = w.defined ? py::object(py::float_(w.value)) : py::object(py::none()),
            py::arg("members") = w.members(), py::arg("porosity") = w.porosity,
            py::arg("stress") = py::make_tuple(w.stress[0], w.stress[1], w.stress[2], w.stress[3]),
            py::arg("tally") = tally_dict(w.tally));
      },
      py::arg("x"), py::arg("y"), py::arg("radius"),
      py::arg("rule") = to_string(MeasureParams{}.rule),
      py::arg("form") = std::string(to_string(MeasureParams{}.form)),
      "One circular window: value, members, porosity, stress (sxx, sxy, syx, syy, Pa).");
  model.def("coordination_map", &coordination_map, py::arg("ratio") = py::none(),
            py::arg("radius") = py::none(), py::arg("truth") = py::none(),
            py::arg("invert") = false, py::arg("measure") = py::none(),
            "A coordination map (demdfn.CoordinationMap) of window size `ratio` = R_w/2R (or "
            "`radius` R_w in m; default: the first measure.window_ratios), laid out and counted "
            "as the config's [measure] says; `measure` overrides its keys ({'layout': "
            "'hexagonal', 'rule': 'bonds-only'}). invert=True inverts it against `truth` (a "
            "FractureSet; default the model's fractures).");
  model.def("window_sweep", &window_sweep, py::arg("truth") = py::none(),
            py::arg("measure") = py::none(),
            "The window sweep (demdfn.WindowSweep) of the config's [measure] (with `measure` "
            "overrides: {'window_ratios': [...], 'grid_phases': 4, ...}; no window_ratios: "
            "0.5, 0.6, ..., 1.6) against `truth` (default: the model's fractures), as a run's "
            "stages write window_sweep.json.");
  model.def(
      "test_results",
      [](PyModel& p) {
        if (!p.state().lab) return py::object(py::none());
        py::dict d = python_of_json(test_summary(*p.state().lab).dump()).cast<py::dict>();
        const CurveResults r = p.state().lab->results();
        d["peak_reached"] = r.peak_reached;
        // as summary.json: no strength before a peak was reached
        d["max_stress_pa"] = r.peak_stress;
        d["peak_stress_pa"] =
            r.peak_reached ? py::object(py::float_(r.peak_stress)) : py::object(py::none());
        d["strain_at_peak"] =
            r.peak_reached ? py::object(py::float_(r.strain_at_peak)) : py::object(py::none());
        d["youngs_modulus_pa"] = r.youngs_modulus;
        d["poisson_ratio"] =
            r.poisson_valid ? py::object(py::float_(r.poisson_ratio)) : py::object(py::none());
        const bool brazilian = p.state().config.test.kind == TestParams::Kind::brazilian;
        d["tensile_strength_pa"] = brazilian && r.peak_reached
                                       ? py::object(py::float_(p.state().lab->tensile_strength()))
                                       : py::object(py::none());
        return py::object(d);
      },
      "The lab test's results (summary.json's 'test', the moduli, the peak), None without a "
      "[test].");

  m.def("run_study", &run_study, py::arg("study"), py::arg("out"), py::arg("quick") = false,
        py::arg("jobs") = 0, py::arg("lengths") = std::vector<double>{},
        py::arg("dips") = std::vector<double>{},
        py::arg("arrangements") = std::vector<std::string>{}, py::arg("config") = py::none(),
        py::arg("realisations") = 1, py::arg("image") = "", py::arg("traces") = "",
        py::arg("progress") = false,
        "Runs a study of the paper (single-crack, double-crack, case-1, case-2 or paper) into "
        "`out`, as `demdfn study` does (docs/studies.md): `config` is a dict laid over the "
        "preset, like --config. A rerun reuses finished models. Ctrl-C stops it (the models "
        "in progress checkpoint) and raises KeyboardInterrupt. Read its tables with "
        "demdfn.study.read_tables(out).");
}

}  // namespace demdfn::python
