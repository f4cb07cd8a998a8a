// demdfn.Model: a run of one config held in memory (job/run_state.hpp's RunSession), stepped
// from Python with the GIL released, stoppable with Ctrl-C between chunks of steps; its
// particle and bond fields as read-only numpy views, everything else as copies.
#include <fmt/core.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "bindings.hpp"
#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/csv_writer.hpp"
#include "job/run_state.hpp"
#include "measure/contact_counting.hpp"
#include "output/lab_outputs.hpp"
#include "output/measure_params.hpp"
#include "output/model_summary.hpp"

namespace demdfn::python {
namespace {

namespace fs = std::filesystem;

fs::path image_folder(const py::object& workdir) {
  if (!workdir.is_none()) return fs::path(py::str(workdir).cast<std::string>());
  return fs::temp_directory_path() / fmt::format("demdfn-python-{}", getpid());
}

void apply_threads(const py::object& threads, const Config& config) {
  set_thread_count(threads.is_none() ? config.solver.threads : threads.cast<int>());
}

PyModel build(const py::object& config_value, const py::object& threads,
              const py::object& workdir) {
  Config config = config_of(config_value);
  apply_threads(threads, config);
  const fs::path images = image_folder(workdir);
  py::gil_scoped_release release;
  return PyModel{std::make_unique<RunSession>(std::move(config), images)};
}

PyModel resume(const py::object& folder_value, const py::object& threads,
               const py::object& workdir) {
  const fs::path folder(py::str(folder_value).cast<std::string>());
  if (!fs::exists(folder / "config.toml"))
    throw Error(fmt::format("'{}' is not a demdfn run folder (no config.toml)", folder.string()));
  Config config = load_config_file((folder / "config.toml").string());
  apply_threads(threads, config);
  const fs::path images = workdir.is_none() ? folder : image_folder(workdir);
  py::gil_scoped_release release;
  return PyModel{std::make_unique<RunSession>(std::move(config), images,
                                              (folder / "checkpoint.bin").string())};
}

void checkpoint(const PyModel& m, const py::object& folder_value) {
  const fs::path folder(py::str(folder_value).cast<std::string>());
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error(fmt::format("cannot create folder '{}': {}", folder.string(), ec.message()));
  write_text_file(folder / "config.toml", to_toml(m.state().config));
  py::gil_scoped_release release;
  m.session->checkpoint((folder / "checkpoint.bin").string());
}

// Steps to `target` in chunks of `every` steps: the GIL is released during a chunk; between
// chunks a pending Ctrl-C raises KeyboardInterrupt and `callback(model)` runs (returning False
// stops). Returns the step count reached.
std::uint64_t advance(py::object self, std::uint64_t target, const py::object& callback,
                      std::uint64_t every) {
  PyModel& m = self.cast<PyModel&>();
  every = std::max<std::uint64_t>(1, every);
  while (m.model().step_count < target && !m.session->test_ended()) {
    const std::uint64_t next = std::min(target, m.model().step_count + every);
    {
      py::gil_scoped_release release;
      m.session->advance_to(next);
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback.is_none()) {
      const py::object go_on = callback(self);
      if (!go_on.is_none() && !go_on.cast<bool>()) break;
    }
  }
  return m.model().step_count;
}

template <class T>
py::array view(const Column<T>& column, const py::handle& owner) {
  return view_of(column.data(), column.size(), owner);
}
template <class E>
py::array enum_view(const Column<E>& column, const py::handle& owner) {
  return view_of(reinterpret_cast<const std::uint8_t*>(column.data()), column.size(), owner);
}
template <class T>
py::array copy(const Column<T>& column) {
  return py::array_t<T>(static_cast<py::ssize_t>(column.size()), column.data());
}

py::dict particles(py::object self) {
  const ParticleStore& p = self.cast<PyModel&>().model().particles;
  py::dict d;
  const std::pair<const char*, const Column<double>*> doubles[] = {
      {"x", &p.x},           {"y", &p.y},           {"theta", &p.theta}, {"vx", &p.vx},
      {"vy", &p.vy},         {"omega", &p.omega},   {"fx", &p.fx},       {"fy", &p.fy},
      {"torque", &p.torque}, {"radius", &p.radius}, {"mass", &p.mass},   {"inertia", &p.inertia}};
  for (const auto& [name, column] : doubles) d[name] = view(*column, self);
  d["fixed"] = view(p.fixed, self);
  d["type"] = enum_view(p.type, self);
  d["group"] = view(p.group, self);
  return d;
}

py::dict bonds(py::object self) {
  const BondStore& b = self.cast<PyModel&>().model().bonds;
  py::dict d;
  d["i"] = view(b.i, self);
  d["j"] = view(b.j, self);
  const std::pair<const char*, const Column<double>*> doubles[] = {
      {"rest_length", &b.rest_length},
      {"kn", &b.kn},
      {"ks", &b.ks},
      {"kb", &b.kb},
      {"area", &b.area},
      {"radius", &b.bond_radius},
      {"second_moment", &b.second_moment},
      {"tensile_strength", &b.tensile_strength},
      {"cohesion", &b.cohesion},
      {"fn", &b.fn},
      {"fs", &b.fs},
      {"moment", &b.moment}};
  for (const auto& [name, column] : doubles) d[name] = view(*column, self);
  d["state"] = enum_view(b.state, self);
  return d;
}

py::dict contacts(PyModel& m) {
  const ContactList& c = m.model().contacts;
  py::dict d;
  d["i"] = copy(c.i);
  d["j"] = copy(c.j);
  d["kind"] = py::array_t<std::uint8_t>(static_cast<py::ssize_t>(c.kind.size()),
                                        reinterpret_cast<const std::uint8_t*>(c.kind.data()));
  const std::pair<const char*, const Column<double>*> doubles[] = {
      {"kn", &c.kn},
      {"ks", &c.ks},
      {"friction", &c.friction},
      {"fn", &c.fn},
      {"fs", &c.fs},
      {"touch_distance", &c.touch_distance},
      {"slip_work", &c.slip_work}};
  for (const auto& [name, column] : doubles) d[name] = copy(*column);
  return d;
}

py::dict cracks(PyModel& m) {
  const auto& events = m.model().cracks;
  std::vector<std::uint64_t> step;
  std::vector<double> time, x, y;
  std::vector<std::uint32_t> bond;
  std::vector<std::uint8_t> mode;
  for (const CrackEvent& e : events) {
    step.push_back(e.step);
    time.push_back(e.time);
    x.push_back(e.x);
    y.push_back(e.y);
    bond.push_back(e.bond);
    mode.push_back(static_cast<std::uint8_t>(e.mode));
  }
  return py::dict(py::arg("step") = copy_of(step), py::arg("time") = copy_of(time),
                  py::arg("x") = copy_of(x), py::arg("y") = copy_of(y),
                  py::arg("bond") = copy_of(bond), py::arg("mode") = copy_of(mode));
}

py::list walls(PyModel& m) {
  py::list list;
  for (const Wall& w : m.model().walls)
    list.append(py::dict(py::arg("name") = w.name, py::arg("p1") = py::make_tuple(w.p1.x, w.p1.y),
                         py::arg("p2") = py::make_tuple(w.p2.x, w.p2.y),
                         py::arg("velocity") = py::make_tuple(w.velocity.x, w.velocity.y),
                         py::arg("force") = py::make_tuple(w.force.x, w.force.y),
                         py::arg("work_done") = w.work_done));
  return list;
}

py::list grips(PyModel& m) {
  py::list list;
  for (const Grip& g : m.model().grips)
    list.append(py::dict(py::arg("name") = g.name, py::arg("velocity") = py::make_tuple(g.vx, g.vy),
                         py::arg("force") = py::make_tuple(g.force_x, g.force_y),
                         py::arg("work_done") = g.work_done));
  return list;
}

py::object curve(PyModel& m) {
  if (!m.state().lab) return py::none();
  const auto& rows = m.state().lab->curve();
  std::vector<std::uint64_t> step, broken_tension, broken_shear;
  std::vector<double> time, strain, gauge_strain, lateral, stress, gauge_stress, top, bottom;
  for (const CurveRow& r : rows) {
    step.push_back(r.step);
    time.push_back(r.time);
    strain.push_back(r.axial_strain);
    gauge_strain.push_back(r.gauge_axial_strain);
    lateral.push_back(r.gauge_lateral_strain);
    stress.push_back(r.axial_stress);
    gauge_stress.push_back(r.gauge_axial_stress);
    top.push_back(r.force_top);
    bottom.push_back(r.force_bottom);
    broken_tension.push_back(r.broken_tension);
    broken_shear.push_back(r.broken_shear);
  }
  py::dict d;
  d["step"] = copy_of(step);
  d["time"] = copy_of(time);
  d["axial_strain"] = copy_of(strain);
  d["gauge_axial_strain"] = copy_of(gauge_strain);
  d["gauge_lateral_strain"] = copy_of(lateral);
  d["axial_stress"] = copy_of(stress);
  d["gauge_axial_stress"] = copy_of(gauge_stress);
  d["force_top"] = copy_of(top);
  d["force_bottom"] = copy_of(bottom);
  d["broken_tension"] = copy_of(broken_tension);
  d["broken_shear"] = copy_of(broken_shear);
  return d;
}

py::array counts(PyModel& m, const std::string& rule) {
  const auto r = count_rule_from_name(rule);
  if (!r) {
    std::string names;
    for (const std::string& n : count_rule_names()) names += (names.empty() ? "" : ", ") + n;
    throw py::value_error(fmt::format("unknown count rule '{}' (one of {})", rule, names));
  }
  return copy_of(contact_counts(m.model(), *r));
}

}  // namespace

void bind_model(py::module_& module) {
  py::class_<PyModel>(module, "Model",
                      R"(A model built from a run configuration, as `demdfn run` builds it.

The fractures of [[dfn]] are inserted and the [test] is set up; step() and run() step it as the
program does, so after the same steps state_hash equals the program's (summary.json). The GIL
is released while it steps; threads as solver.threads (or `threads`), same bits for any count.

Fields: `particles` and `bonds` are dicts of read-only numpy views of the model's own arrays
(zero-copy, live: they change as the model steps; they keep the model alive; np.array(v) takes
a copy). `contacts`, `cracks`, `curve`, `walls` and `grips` are copies (the contact list is
rebuilt as the model runs).)")
      .def(py::init(&build), py::arg("config"), py::arg("threads") = py::none(),
           py::arg("workdir") = py::none(),
           "Builds the model of `config` (a demdfn.Config, a dict or TOML text). `threads`: "
           "None for solver.threads. `workdir`: where [[dfn]] image entries write their "
           "pictures (a temporary folder by default).")
      .def_static("resume", &resume, py::arg("folder"), py::arg("threads") = py::none(),
                  py::arg("workdir") = py::none(),
                  "Continues a run from a folder written by checkpoint() or by `demdfn run` "
                  "(config.toml + checkpoint.bin), bit for bit.")
      .def("checkpoint", &checkpoint, py::arg("folder"),
           "Writes config.toml and checkpoint.bin into `folder` (created): Model.resume(folder) "
           "or `demdfn run --resume folder` continue from there.")
      .def(
          "step",
          [](py::object self, std::uint64_t n) {
            const std::uint64_t now = self.cast<PyModel&>().model().step_count;
            return advance(self, now + n, py::none(), 1000);
          },
          py::arg("n") = 1,
          "Takes n steps (fewer when the test's stop criterion ends the run); returns the step "
          "count. Ctrl-C raises KeyboardInterrupt within 1000 steps.")
      .def(
          "run",
          [](py::object self, const py::object& until, const py::object& callback,
             std::uint64_t every) {
            const std::uint64_t target = until.is_none()
                                             ? self.cast<PyModel&>().state().config.solver.steps
                                             : until.cast<std::uint64_t>();
            return advance(self, target, callback, every);
          },
          py::arg("until") = py::none(), py::arg("callback") = py::none(), py::arg("every") = 1000,
          "Steps until step `until` (None: the config's solver.steps) or the test's end; "
          "returns the step count. Every `every` steps `callback(model)` runs (returning False "
          "stops) and a Ctrl-C raises KeyboardInterrupt (the model stays usable: checkpoint it).")
      .def(
          "finish", [](PyModel& m) { m.session->finish(); },
          "Fires the test's end stages (peak, pre_peak, end) once, as at the end of a run.")
      .def_property_readonly(
          "step_count", [](PyModel& m) { return m.model().step_count; }, "Steps taken.")
      .def_property_readonly(
          "time", [](PyModel& m) { return m.model().time; }, "Simulated time, s.")
      .def_property_readonly(
          "time_step", [](PyModel& m) { return m.model().time_step; }, "Time step, s.")
      .def_property_readonly(
          "test_ended", [](PyModel& m) { return m.session->test_ended(); },
          "Whether the test's stop criterion ended the run.")
      .def_property_readonly(
          "state_hash", [](PyModel& m) { return m.model().state_hash(); },
          "Fingerprint of the dynamic state (int), as summary.json's "
          "state_hash (hex).")
      .def_property_readonly(
          "config", [](PyModel& m) { return m.state().config; }, "The model's demdfn.Config.")
      .def_property_readonly("particles", &particles,
                             "Dict of read-only zero-copy views: x, y, theta, vx, vy, omega, "
                             "fx, fy, torque, radius, mass, inertia (float64), fixed, type "
                             "(uint8: 1 regular, 2 joint), group (int32).")
      .def_property_readonly("bonds", &bonds,
                             "Dict of read-only zero-copy views: i, j (int32), rest_length, kn, "
                             "ks, kb, area, radius, second_moment, tensile_strength, cohesion, "
                             "fn, fs, moment (float64), state (uint8: 0 intact, 1 broken in "
                             "tension, 2 broken in shear, 3 removed by a fracture).")
      .def_property_readonly("contacts", &contacts,
                             "Dict of copies of the contact list: i, j, kind (0 regular, 1 "
                             "joint), kn, ks, friction, fn, fs, touch_distance, slip_work.")
      .def_property_readonly("cracks", &cracks,
                             "Dict of copies of the crack events: step, time, x, y (bond "
                             "mid-point), bond, mode (1 tension, 2 shear).")
      .def_property_readonly("walls", &walls, "The walls (platens) as a list of dicts.")
      .def_property_readonly("grips", &grips, "The grips as a list of dicts.")
      .def_property_readonly("curve", &curve,
                             "The test's stress-strain record as a dict of arrays (copies), "
                             "None without a test.")
      .def_property_readonly(
          "stages",
          [](PyModel& m) {
            py::list list;
            for (const auto& s : m.session->stages())
              list.append(py::dict(py::arg("name") = s.name, py::arg("step") = s.step,
                                   py::arg("axial_strain") = s.axial_strain,
                                   py::arg("axial_stress") = s.axial_stress));
            return list;
          },
          "The measurement stages reached so far: list of {name, step, axial_strain, "
          "axial_stress}.")
      .def(
          "summary",
          [](PyModel& m) {
            nlohmann::json j = model_summary(m.model());
            if (m.state().lab) j["test"] = test_summary(*m.state().lab);
            j["state_hash"] = fmt::format("{:016x}", m.model().state_hash());
            return python_of_json(j.dump());
          },
          "The headline numbers as summary.json has them (particles, bonds, energies, ...).")
      .def(
          "energy",
          [](PyModel& m) {
            const EnergyLedger e = m.model().energy();
            return py::dict(py::arg("kinetic") = e.kinetic, py::arg("bond_strain") = e.bond_strain,
                            py::arg("contact_strain") = e.contact_strain,
                            py::arg("damping_dissipated") = e.damping_dissipated,
                            py::arg("friction_dissipated") = e.friction_dissipated,
                            py::arg("bond_break_released") = e.bond_break_released,
                            py::arg("boundary_work") = e.boundary_work);
          },
          "The energy ledger, J.")
      .def(
          "unbalanced_force_ratio", [](PyModel& m) { return m.model().unbalanced_force_ratio(); },
          "Mean unbalanced force over mean contact force.")
      .def("contact_counts", &counts, py::arg("rule") = to_string(MeasureParams{}.rule),
           "Contacts per particle under a counting rule (paper, bonds-only, touching-only, "
           "with-joints, with-walls; docs/coordination.md): an int32 array (a copy).")
      .def("__repr__", [](PyModel& m) {
        return fmt::format("<demdfn.Model: {} particles, {} bonds, step {}>",
                           m.model().particles.size(), m.model().bonds.size(),
                           m.model().step_count);
      });
}

}  // namespace demdfn::python
