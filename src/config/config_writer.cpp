// The resolved configuration as TOML, written section by section from the descriptors: every
// key with its value and unit, defaults filled in, so that parse_config reads it back into an
// equal Config.
#include "config/config_writer.hpp"

#include <fmt/format.h>

#include "config/config_schema.hpp"
#include "config/config_text.hpp"

namespace demdfn {

std::string to_toml(const Config& c) {
  ConfigText w;
  w.comment("demdfn run configuration, resolved: every key with its value, defaults filled in.");
  if (!c.source.empty()) {
    std::string source = c.source;
    for (char& ch : source) {
      if (ch == '\n' || ch == '\r') ch = ' ';
    }
    w.comment(fmt::format("Read from: {}", source));
  }
  w.comment("SI units throughout; the schema is documented in docs/config.md.");
  for (const ConfigSection& section : config_sections()) section.write(c, w);
  return w.take();
}

}  // namespace demdfn
