// The native module demdfn._demdfn: exceptions and the registration of every part.
#include "bindings.hpp"
#include "config/config_error.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"

namespace demdfn::python {
namespace {

// The exception types, created once and never freed (a py::object would be released after
// the interpreter has gone, at exit).
PyObject* error_type = nullptr;
PyObject* config_error_type = nullptr;

// demdfn::ConfigError -> demdfn.ConfigError (with its parts as attributes), every other
// demdfn::Error -> demdfn.Error.
void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const ConfigError& e) {
    py::object exc = py::reinterpret_borrow<py::object>(config_error_type)(e.what());
    exc.attr("source") = e.source();
    exc.attr("line") = e.position().line;
    exc.attr("column") = e.position().column;
    exc.attr("key") = e.key();
    exc.attr("rule") = e.rule();
    PyErr_SetObject(config_error_type, exc.ptr());
  } catch (const Error& e) {
    PyErr_SetString(error_type, e.what());
  }
}

}  // namespace

py::object python_of_json(const std::string& json_text) {
  return py::module_::import("json").attr("loads")(json_text);
}

}  // namespace demdfn::python

PYBIND11_MODULE(_demdfn, m) {
  using namespace demdfn::python;
  m.doc() = "demdfn's native bindings; use the package `demdfn` (docs/python.md).";
  error_type =
      PyErr_NewExceptionWithDoc("demdfn.Error", "An error of demdfn (bad input, a bad file, ...).",
                                PyExc_RuntimeError, nullptr);
  const py::tuple bases = py::make_tuple(py::handle(error_type), py::handle(PyExc_ValueError));
  config_error_type = PyErr_NewExceptionWithDoc(
      "demdfn.ConfigError",
      "A configuration error: 'source:line:column: key: rule'; attributes source, line, "
      "column (0: unknown), key and rule.",
      bases.ptr(), nullptr);
  if (error_type == nullptr || config_error_type == nullptr) throw py::error_already_set();
  m.attr("Error") = py::handle(error_type);
  m.attr("ConfigError") = py::handle(config_error_type);
  py::register_exception_translator(&translate);
  m.attr("__version__") = DEMDFN_VERSION;
  m.def("set_threads", &demdfn::set_thread_count, py::arg("threads"),
        "Sets the number of threads of the native work (0: OpenMP's default). Results are the "
        "same bits for any number.");
  m.def("threads", &demdfn::thread_count, "The number of threads the native work runs on.");
  bind_config(m);
  bind_model(m);
  bind_fractures(m);
  bind_measurement(m);
}
