// Shared pieces of the Python bindings (python/src/*.cpp): the exception types, the config
// conversion and numpy views. Bindings stay thin: everything they compute is a library call.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/config_value.hpp"
#include "job/run_state.hpp"

namespace demdfn::python {

namespace py = pybind11;

// demdfn.Model: one run held in memory (job/run_state.hpp).
struct PyModel {
  std::unique_ptr<RunSession> session;
  Model& model() { return session->state().model; }
  const RunState& state() const { return session->state(); }
};

// A JSON value of the library (a report, a summary) as plain Python values.
py::object python_of_json(const std::string& json_text);

// A Python value (dict, list, str, bool, int, float, numpy scalar) as a configuration tree.
// `key` names the value in the message of a ConfigError for a value of no TOML type.
ConfigValue tree_of(const py::handle& value, const std::string& source, const std::string& key);
// A tree as plain Python values (dicts, lists, str, bool, int, float).
py::object python_of(const ConfigValue& value);

// A Config from a demdfn.Config, a dict or TOML text.
Config config_of(const py::handle& value);

// A read-only numpy array over `n` items of `data` (zero-copy), keeping `owner` alive.
template <class T>
py::array view_of(const T* data, std::size_t n, const py::handle& owner) {
  py::array a(py::dtype::of<T>(), {static_cast<py::ssize_t>(n)},
              {static_cast<py::ssize_t>(sizeof(T))}, data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
// A numpy array owning a copy of `values`.
template <class T>
py::array copy_of(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

void bind_config(py::module_& m);
void bind_model(py::module_& m);
void bind_fractures(py::module_& m);
void bind_measurement(py::module_& m);

}  // namespace demdfn::python
