// demdfn.Config: a run configuration from a dict, TOML text or a file, validated by the
// library's descriptors (config_sections.cpp) with the program's messages, and written back as
// a dict through the resolved-config writer (nothing here restates a key).
#include <fmt/core.h>

#include "bindings.hpp"
#include "config/config_error.hpp"
#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "config/descriptor.hpp"
#include "config/toml_reader.hpp"

namespace demdfn::python {

ConfigValue tree_of(const py::handle& value, const std::string& source, const std::string& key) {
  if (py::isinstance<py::bool_>(value)) return ConfigValue::of(value.cast<bool>());
  if (py::isinstance<py::str>(value)) return ConfigValue::of(value.cast<std::string>());
  if (PyIndex_Check(value.ptr()) && !PyFloat_Check(value.ptr()))
    return ConfigValue::of(value.cast<std::int64_t>());
  if (PyFloat_Check(value.ptr()) || py::hasattr(value, "__float__"))
    return ConfigValue::of(value.cast<double>());
  if (py::isinstance<py::dict>(value)) {
    ConfigValue table = ConfigValue::table();
    for (auto [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        fail_config(source, {}, key,
                    fmt::format("keys are strings, got {}", py::repr(k).cast<std::string>()));
      const std::string name = k.cast<std::string>();
      table.entries.emplace_back(name, tree_of(v, source, key.empty() ? name : key + "." + name));
    }
    return table;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    ConfigValue array = ConfigValue::array();
    std::size_t k = 0;
    for (const py::handle item : value)
      array.items.push_back(tree_of(item, source, fmt::format("{}[{}]", key, k++)));
    return array;
  }
  fail_config(source, {}, key,
              fmt::format("expected a bool, int, float, str, list or dict, got {}",
                          py::repr(value).cast<std::string>()));
}

py::object python_of(const ConfigValue& value) {
  switch (value.type) {
    case ConfigValue::Type::boolean:
      return py::bool_(value.boolean);
    case ConfigValue::Type::integer:
      return py::int_(value.integer);
    case ConfigValue::Type::number:
      return py::float_(value.number);
    case ConfigValue::Type::string:
      return py::str(value.string);
    case ConfigValue::Type::array: {
      py::list list;
      for (const ConfigValue& item : value.items) list.append(python_of(item));
      return list;
    }
    case ConfigValue::Type::table: {
      py::dict dict;
      for (const auto& [name, item] : value.entries) dict[py::str(name)] = python_of(item);
      return dict;
    }
    case ConfigValue::Type::other:
      break;
  }
  return py::none();
}

namespace {

Config from_dict(const py::dict& values, const std::string& source) {
  return config_from_tree(tree_of(values, source, ""), source);
}

// The config with `values` (a nested dict) laid over it, validated again.
Config updated(const Config& base, const py::dict& values, const std::string& source) {
  Config config = base;
  KeyLocations locations;
  apply_config_layer(config, tree_of(values, source, ""), source, &locations);
  validate_config(config, KeyChecker(source, &locations));
  return config;
}

py::dict resolved_dict(const Config& config) {
  return python_of(read_toml(to_toml(config), "resolved config")).cast<py::dict>();
}

py::list schema() {
  py::list sections;
  for (const SectionInfo& s : config_schema()) {
    py::list keys;
    for (const KeyInfo& k : s.keys)
      keys.append(
          py::dict(py::arg("name") = k.name, py::arg("type") = std::string(to_string(k.type)),
                   py::arg("unit") = k.unit, py::arg("doc") = k.doc, py::arg("rule") = k.rule,
                   py::arg("default") = k.default_text, py::arg("required") = k.required,
                   py::arg("choices") = k.choices, py::arg("applies") = k.applies));
    sections.append(py::dict(py::arg("path") = s.path, py::arg("array") = s.array,
                             py::arg("title") = s.title, py::arg("doc") = s.doc,
                             py::arg("keys") = keys));
  }
  return sections;
}

}  // namespace

Config config_of(const py::handle& value) {
  if (py::isinstance<Config>(value)) return value.cast<Config>();
  if (py::isinstance<py::dict>(value)) return from_dict(value.cast<py::dict>(), "<dict>");
  if (py::isinstance<py::str>(value)) return parse_config(value.cast<std::string>(), "<string>");
  throw py::type_error("expected a demdfn.Config, a dict or TOML text, got " +
                       py::repr(value).cast<std::string>());
}

void bind_config(py::module_& m) {
  py::class_<Config>(m, "Config", R"(A run configuration (docs/config.md), validated.

Make one with Config.from_dict, Config.from_toml, Config.from_file or Config() (every key at
its default); a bad key or value raises demdfn.ConfigError with the program's message
'source:line:column: key: rule'. The resolved form (every key with its value) is to_dict() or
to_toml(); updated(dict) lays a partial dict over a copy (a parameter sweep).)")
      .def(py::init<>(), "Every key at its default.")
      .def_static("from_dict", &from_dict, py::arg("values"), py::arg("source") = "<dict>",
                  "A config from a nested dict laid out as the TOML file ({'sample': {'width': "
                  "0.05}, 'stage': [{...}]}); `source` names it in messages.")
      .def_static("from_toml", &parse_config, py::arg("text"), py::arg("source") = "<string>",
                  py::call_guard<py::gil_scoped_release>(), "A config from TOML text.")
      .def_static(
          "from_file", [](const py::object& path) { return load_config_file(py::str(path)); },
          py::arg("path"), "A config read from a TOML file (a str or a pathlib.Path).")
      .def("updated", &updated, py::arg("values"), py::arg("source") = "<dict>",
           "A copy with the keys of `values` (a nested dict) replaced, validated again.")
      .def("to_dict", &resolved_dict, "The resolved config: every key with its value.")
      .def("to_toml", &to_toml, "The resolved config as TOML (as a run folder's config.toml).")
      .def_readonly("source", &Config::source, "Where the config was read from.")
      .def("__eq__", [](const Config& a, const Config& b) { return a == b; })
      .def("__repr__", [](const Config& c) { return "<demdfn.Config from " + c.source + ">"; })
      .def_static("schema", &schema,
                  "Every section and key of a run configuration (the descriptors of "
                  "docs/config.md): a list of dicts {path, array, title, doc, keys: [{name, "
                  "type, unit, doc, rule, default, required, choices, applies}]}.");
}

}  // namespace demdfn::python
