// docs/config.md, generated from the descriptors: the prose around the tables is here, each
// section's table and its notes come from config_schema().
#include "config/config_docs.hpp"

#include <fmt/format.h>

#include "config/descriptor.hpp"

namespace demdfn {
namespace {

constexpr const char* kIntro = R"(# Run configuration (TOML)

<!-- Generated from the key descriptors (src/config/config_sections.cpp,
     src/config/dfn_sections.cpp) by `demdfn docs config`; edit those, not this file. -->

A run is described by one [TOML](https://toml.io) file. It is read once into typed structs
(`src/config/config.hpp`: each section is the parameter struct of the stage that uses it) by
`load_config_file` / `parse_config` (`src/config/config_parser.hpp`); nothing downstream reads
TOML. Every key is optional unless marked *required*; an empty file is a valid configuration
(the defaults below: a 100 mm × 100 mm hexagonal sample of 0.5 mm disks with the paper
preset's micro-parameters, no walls, 1000 steps).

All values are SI: m, kg, s, N, Pa. Angles are in degrees where the key says so.

```cpp
#include "config/config_parser.hpp"
#include "config/config_writer.hpp"

demdfn::Config c = demdfn::load_config_file("run.toml");  // throws demdfn::ConfigError
std::string resolved = demdfn::to_toml(c);                 // every key, defaults filled in
demdfn::validate_config(c, "built in code");               // the same rules, for a Config made in C++
```

The tables below are also available at run time (`config_schema()` in
`src/config/descriptor.hpp`): key, type, unit, default, rule and text of every key.

## Types

| Type    | Written as                          | Notes |
|---------|-------------------------------------|-------|
| number  | `0.1`, `20e9`, `2` (an integer)     | a TOML float or integer; must be finite (`inf`, `nan` rejected) |
| integer | `1000`                              | a TOML integer only (`1.5` and `1e3` are rejected); counts and seeds must be >= 0 and fit a TOML integer (at most 2^63 − 1) |
| boolean | `true` / `false`                    | not `1` / `0` |
| string  | `"top"`                             | |
| point   | `[0.0, 0.1]`                        | exactly two numbers `[x, y]` |
| numbers | `[0.5, 0.6]`                        | an array of numbers |
| choice  | `"hexagonal"`                       | one of the listed strings |
| table   | `{ distribution = "uniform", min = 0.01, max = 0.02 }` | a table with its own keys (below) |
| tables  | `[[dfn.sets]]` blocks               | an array of tables |

## Errors

Every problem is a `demdfn::ConfigError` (a `demdfn::Error`) whose message names the file, the
line and column, the full key and the rule broken, in one format for every section, `[[dfn]]`
entries and `dfn generate` spec files alike:

```
hex.toml:12:11: material.density: expected a positive number (kg/m^3), got -3
hex.toml:3:1: packing.radus: unknown key (did you mean 'radius'?); valid keys in [packing]: type, radius, radius_ratio, seed, bond_gap_tolerance
hex.toml:1:2: materail: unknown table (did you mean 'material'?); valid top-level tables: sample, packing, material, wall, grip, solver, output, test, stage, measure, dfn
hex.toml:2:9: solver.steps: expected an integer, got 1.5
hex.toml:2:9: sample.shape: expected one of "rectangle", "disc", got "square"
hex.toml:4:6: wall[0].p2: a wall needs two distinct end points: p2 equals p1 = [0, 0.1]
hex.toml:9:10: dfn[0].length: must be > 0
hex.toml:3:8: invalid TOML: Error while parsing key-value pair: expected '=', saw '0'
run.toml: no such config file (check the path)
```

The position is that of the offending value (or key, for unknown keys; or table header, for
missing required keys and rules of a whole table). A rule about a key left at its default
points at the key that made it fail (e.g. `sample.width` is reported at `packing.radius` when a
large radius makes the default width too small). `validate_config` on a Config built in code
applies the same rules; its messages name the given source and the key, without a line.

## The resolved configuration

`to_toml(config)` writes every key with its value (defaults filled in, units as comments).
Each run stores it in its output folder as `config.toml`; reading it back with `parse_config`
gives an equal `Config` (floats are written in their shortest exact form). An optional key that
is absent (an automatic time step, say) is written as a comment, since absence is what it
means. `[[dfn]]` entries are written key by key with the paths of `file` and `image` entries
made absolute, and a Baecher entry's `orientation` as its one `sets` entry. (Earlier versions
copied each `[[dfn]]` table as written; such files still read back to the same entries.)

## Adding a key

Add the member, with its default, to the stage's parameter struct and one line to the
section's table in `src/config/config_sections.cpp` (type, unit, domain, texts); a rule
between keys goes to `src/config/config_rules.cpp`. The parser, the validator, the writer and
the bindings follow; regenerate this file with `demdfn docs config > docs/config.md` (a test
compares them).
)";

std::string row_default(const KeyInfo& k) {
  if (k.required) return "*required*";
  if (!k.default_doc.empty()) return k.default_doc;
  if (k.default_text.empty()) return k.absent.empty() ? "—" : "absent: " + k.absent;
  return fmt::format("`{}`", k.default_text);
}

std::string row_rule(const KeyInfo& k) {
  std::vector<std::string> parts;
  if (!k.rule.empty()) parts.push_back(k.rule);
  if (!k.choices.empty()) {
    std::string names;
    for (const std::string& c : k.choices)
      names += fmt::format("{}`\"{}\"`", names.empty() ? "" : ", ", c);
    parts.push_back(names);
  }
  if (!k.doc.empty()) parts.push_back(k.doc);
  if (!k.default_text.empty() && !k.absent.empty()) parts.push_back("absent: " + k.absent);
  if (!k.applies.empty()) parts.push_back("only with " + k.applies);
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

// A paragraph broken into lines of at most 96 characters (at spaces).
std::string wrapped(const std::string& text) {
  std::string out, line;
  std::size_t from = 0;
  while (from < text.size()) {
    std::size_t to = text.find(' ', from);
    if (to == std::string::npos) to = text.size();
    const std::string word = text.substr(from, to - from);
    if (!line.empty() && line.size() + 1 + word.size() > 96) {
      out += line + "\n";
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += word;
    from = to + 1;
  }
  return out + line + "\n";
}

std::string section_heading(const SectionInfo& s) {
  const bool nested = s.path.find('.') != std::string::npos;
  const std::string name = s.array ? fmt::format("[[{}]]", s.path) : fmt::format("[{}]", s.path);
  std::string h = fmt::format("{} `{}`", nested ? "###" : "##", name);
  if (!s.title.empty()) h += " " + s.title;
  return h;
}

}  // namespace

std::string config_reference_markdown() {
  std::string md = kIntro;
  for (const SectionInfo& s : config_schema()) {
    md += "\n" + section_heading(s) + "\n\n";
    if (!s.doc.empty()) md += wrapped(s.doc) + "\n";
    md += "| Key | Type | Unit | Default | Rule |\n|-----|------|------|---------|------|\n";
    for (const KeyInfo& k : s.keys)
      md += fmt::format("| `{}` | {} | {} | {} | {} |\n", k.name, to_string(k.type),
                        k.unit.empty() ? "—" : k.unit, row_default(k), row_rule(k));
  }
  return md;
}

}  // namespace demdfn
