#include "config/dfn_spec_file.hpp"

#include <fmt/format.h>

#include "config/config_rules.hpp"
#include "config/dfn_sections.hpp"
#include "config/section_io.hpp"
#include "config/toml_reader.hpp"
#include "dfn/text_input.hpp"

namespace demdfn {
namespace {

Domain read_domain(const KeyReader& r) {
  r.reject_unknown({"rectangle", "circle"});
  const ConfigValue* rect = r.table()->find("rectangle");
  const ConfigValue* circle = r.table()->find("circle");
  if ((rect != nullptr) == (circle != nullptr))
    r.fail_table("", "give exactly one of rectangle = [x0, y0, x1, y1] or circle = [cx, cy, r]");
  try {
    if (rect != nullptr) {
      const auto v = r.numbers(*rect, "rectangle", 4, "[x0, y0, x1, y1]");
      return Domain::rectangle(v[0], v[1], v[2], v[3]);
    }
    const auto c = r.numbers(*circle, "circle", 3, "[cx, cy, r]");
    return Domain::circle({c[0], c[1]}, c[2]);
  } catch (const ConfigError&) {
    throw;
  } catch (const Error& e) {
    r.fail_key(rect != nullptr ? "rectangle" : "circle", e.what());
  }
}

// The validator of run configurations on the entries: every key's domain (the descriptors',
// nested tables included), then the rules between keys.
void check(const std::vector<DfnSpec>& entries, const std::string& source,
           const KeyLocations& locations) {
  const KeyChecker checker(source, &locations);
  for (std::size_t k = 0; k < entries.size(); ++k)
    check_section(dfn_entry_section(), entries[k], fmt::format("dfn[{}]", k), checker);
  check_dfn_entries(checker, entries);
}

}  // namespace

DfnSpec parse_dfn_spec_string(std::string_view toml_text, const std::string& source) {
  const ConfigValue root = read_toml(toml_text, source);
  KeyLocations locations;
  DfnSpec spec = read_dfn_entry(KeyReader(source, &locations, &root, "dfn[0]"));
  check({spec}, source, locations);
  return spec;
}

DfnSpecFile parse_dfn_spec_document(std::string_view toml_text, const std::string& source) {
  return dfn_spec_document(read_toml(toml_text, source), source);
}

DfnSpecFile dfn_spec_document(const ConfigValue& root, const std::string& source) {
  KeyLocations locations;
  const KeyReader r(source, &locations, &root, "");
  r.reject_unknown({"domain", "dfn"});
  DfnSpecFile out;
  out.source = source;
  if (const ConfigValue* d = root.find("domain")) {
    if (!d->is_table())
      r.fail(*d, "domain", fmt::format("expected a table [domain], got {}", describe(*d)));
    out.domain = read_domain(r.nested(d, "domain"));
  }
  const ConfigValue* entries = root.find("dfn");
  if (entries == nullptr)
    r.fail_table("", "no [[dfn]] entry: add at least one [[dfn]] table with a kind");
  if (!entries->is_array_of_tables())
    r.fail(*entries, "dfn", "expected [[dfn]] tables (an array of tables)");
  for (std::size_t k = 0; k < entries->items.size(); ++k)
    out.entries.push_back(read_dfn_entry(r.nested(&entries->items[k], fmt::format("dfn[{}]", k))));
  if (out.entries.empty()) r.fail_table("", "no [[dfn]] entry");
  check(out.entries, source, locations);
  return out;
}

Domain dfn_spec_domain(const ConfigValue& table, const std::string& source) {
  KeyLocations locations;
  return read_domain(KeyReader(source, &locations, &table, "domain"));
}

DfnSpecFile parse_dfn_spec_file(const std::string& path) {
  return parse_dfn_spec_document(read_text_file(path), path);
}

}  // namespace demdfn
