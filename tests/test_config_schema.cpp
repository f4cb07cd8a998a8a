// The key descriptors (config/descriptor.hpp) as the one statement of the configuration: the
// committed docs/config.md is what they generate, every key the parser accepts is documented
// and every documented key is accepted, every key reads back to the value written
// (parse(write(c)) == c) for every section and every kind of [[dfn]] entry, and every error of
// a configuration, wherever it comes from, has the one format FILE:LINE:COLUMN: KEY: RULE.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "config/config_docs.hpp"
#include "config/config_error.hpp"
#include "config/config_overlay.hpp"
#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "config/descriptor.hpp"
#include "config/dfn_spec_file.hpp"
#include "config_fixtures.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::read_file;
using testing::test_dir;
using testing::write_file;

// (section path, key) of every `key = value` line of a resolved config.
std::set<std::pair<std::string, std::string>> written_keys(const std::string& text) {
  std::set<std::pair<std::string, std::string>> keys;
  std::istringstream in(text);
  std::string section;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(line.find_first_not_of('['));
      section = section.substr(0, section.find(']'));
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) keys.insert({section, line.substr(0, eq)});
  }
  return keys;
}

const SectionInfo* section_of(const std::string& path) {
  for (const SectionInfo& s : config_schema())
    if (s.path == path) return &s;
  return nullptr;
}

bool documents(const SectionInfo& s, const std::string& key) {
  for (const KeyInfo& k : s.keys)
    if (k.name == key) return true;
  return false;
}

// A configuration with a value other than the default for every key it can hold.
Config full_config(const fs::path& dir) {
  write_file(dir / "traces.csv", "x1,y1,x2,y2\n0.01,0.01,0.02,0.02\n");
  write_file(dir / "map.png", "");  // only parsed, never read
  const std::string text = testing::full_model_config(R"(
[material.joint]
model = "smooth"
friction = 0.3
normal_stiffness = 1e9
shear_stiffness = 5e8
dilation_deg = 5.0
[output]
vtk_interval = 50
progress_interval = 25
state_files = false
aperture_interval = 7
[test]
type = "compression"
strain_rate = 0.25
platen_velocity = 0.01
platen_friction = 0.1
grip_thickness = 3.0
grip_lateral_free = false
equilibration_steps = 10
ramp_steps = 100
max_strain = 0.01
post_peak_fraction = 0.5
record_interval = 5
fit_from = 0.2
fit_to = 0.6
[[stage]]
name = "early"
at = "strain"
value = 0.001
[[stage]]
at = "pre_peak"
value = 0.5
[measure]
window_ratios = [0.5, 0.75]
map_ratios = [0.75]
rule = "with-joints"
form = "thornton"
spacing_factor = 1.5
margin = 2.0
invert = false
extraction = "skeleton"
tolerance = 0.1
[[dfn]]
kind = "single"
set = 3
aperture = 1e-4
name = "one"
length = 0.01
dip = 30.0
centre = [0.01, 0.015]
clip = true
[[dfn]]
kind = "double"
arrangement = "collinear"
length = 0.004
dip = -10.0
gap = 0.001
[[dfn]]
kind = "double"
arrangement = "stacked"
length = 0.004
spacing = 0.002
offset = 0.001
[[dfn]]
kind = "double"
arrangement = "distant"
length = 0.004
normal_separation = 0.005
along_separation = 0.001
[[dfn]]
kind = "baecher"
p21 = 30.0
seed = 9
length = { distribution = "lognormal", mean = 0.004, sd = 0.001, min = 0.001, max = 0.01 }
truncate = false
margin = 0.001
max_fractures = 1000
[[dfn.sets]]
weight = 2.0
id = 4
orientation = { distribution = "von_mises", mean = 30.0, kappa = 4.0 }
length = { distribution = "power_law", exponent = 2.5, min = 0.001, max = 0.01 }
[[dfn.sets]]
orientation = { distribution = "uniform", min = 10.0, max = 80.0 }
[[dfn]]
kind = "baecher"
count = 20
length = 0.003
orientation = { distribution = "constant", dip = 45.0 }
[[dfn]]
kind = "file"
path = "traces.csv"
format = "csv"
scale = 0.5
offset = [0.001, 0.002]
flip_y = true
skip_invalid = true
clip = true
[[dfn]]
kind = "file"
path = "traces.csv"
fit = [0.01, 0.02]
[[dfn]]
kind = "list"
segments = [[0.001, 0.002, 0.01, 0.012], [0.0, 0.0, 0.005, 0.0]]
[[dfn]]
kind = "image"
path = "map.png"
grey = "red"
stretch = true
smooth = 1.5
background_median = 41
threshold = 128
fractures = "bright"
close = 3
fill_holes = 20
min_component = 5
thinning = "guo-hall"
spur = 4.0
junction_merge = 2.0
bridge = 3.0
join = false
join_angle = 20.0
tolerance = 1.5
min_length = 6.0
crop = [10.0, 20.0, 400.0, 300.0]
pixel_size = 1e-4
offset = [0.001, 0.0]
pictures = false
clip = true
[[dfn]]
kind = "image"
path = "map.png"
threshold = "adaptive"
adaptive_block = 31
adaptive_offset = 5.0
disc = [50.0, 60.0, 40.0]
width = 0.02
)");
  Config c;
  c.source = (dir / "full.toml").string();
  apply_config_layer(c, ConfigLayer(text, c.source).tree, c.source);
  return c;
}

TEST(ConfigSchema, TheCommittedReferenceIsTheGeneratedOne) {
  const std::string committed = read_file(fs::path(DEMDFN_SOURCE_DIR) / "docs" / "config.md");
  EXPECT_TRUE(committed == config_reference_markdown())
      << "docs/config.md differs from what the key descriptors generate; regenerate it with\n"
         "  build/release/demdfn docs config > docs/config.md";
}

TEST(ConfigSchema, EveryKeyTheParserAcceptsIsDocumented) {
  const Config c = full_config(test_dir("config_schema_documented"));
  const auto keys = written_keys(to_toml(c));
  EXPECT_GT(keys.size(), 100u);
  for (const auto& [section, key] : keys) {
    const SectionInfo* s = section_of(section);
    ASSERT_NE(s, nullptr) << "section [" << section << "] is not in the schema";
    EXPECT_TRUE(documents(*s, key)) << section << "." << key << " is written but not documented";
  }
  // And the nested tables of a Baecher entry.
  for (const char* nested : {"dfn.length", "dfn.orientation", "dfn.sets"})
    EXPECT_NE(section_of(nested), nullptr) << nested;
  const std::string docs = config_reference_markdown();
  for (const SectionInfo& s : config_schema())
    for (const KeyInfo& k : s.keys) EXPECT_THAT(docs, HasSubstr("| `" + k.name + "` |"));
}

TEST(ConfigSchema, EveryDocumentedKeyIsAccepted) {
  // Each key of a plain table section, at its documented default, in a file of its own.
  for (const SectionInfo& s : config_schema()) {
    if (s.array || s.path.rfind("dfn", 0) == 0) continue;
    for (const KeyInfo& k : s.keys) {
      if (k.default_text.empty()) continue;  // optional keys absent by default
      const std::string text = "[" + s.path + "]\n" + k.name + " = " + k.default_text + "\n";
      Config c;
      EXPECT_NO_THROW(apply_config_layer(c, ConfigLayer(text, "one.toml").tree, "one.toml"))
          << text;
    }
  }
}

TEST(ConfigSchema, EveryKeyReadsBackToTheValueWritten) {
  const fs::path dir = test_dir("config_schema_round_trip");
  const Config c = full_config(dir);
  const std::string text = to_toml(c);
  Config back;
  apply_config_layer(back, ConfigLayer(text, "back.toml").tree, "back.toml");
  EXPECT_TRUE(back == c) << text;
  ASSERT_EQ(back.dfn.size(), c.dfn.size());
  for (std::size_t k = 0; k < c.dfn.size(); ++k) EXPECT_TRUE(back.dfn[k] == c.dfn[k]) << k;
  back.source = c.source;
  EXPECT_EQ(to_toml(back), text) << "the writer is stable";
  // A value changed in any key makes the configs differ (the comparison sees every key).
  Config other = back;
  other.dfn[4].baecher.sets[0].weight = 3.0;
  EXPECT_FALSE(other == c);
  // Every key of the full configuration was written (none skipped by the writer).
  const auto keys = written_keys(text);
  for (const char* key : {"spacing_factor", "dilation_deg", "guard_interval", "adaptive_block",
                          "max_fractures", "normal_separation", "skip_invalid", "segments"})
    EXPECT_TRUE(std::any_of(keys.begin(), keys.end(), [&](const auto& p) {
      return p.second == key;
    })) << key;
}

TEST(ConfigSchema, DefaultsAreTheParameterStructsDefaults) {
  const SectionInfo* sample = section_of("sample");
  ASSERT_NE(sample, nullptr);
  std::map<std::string, std::string> d;
  for (const KeyInfo& k : sample->keys) d[k.name] = k.default_text;
  EXPECT_EQ(d["shape"], "\"rectangle\"");
  EXPECT_EQ(d["width"], "0.1");
  EXPECT_EQ(d["thickness"], "1.0");
  const SectionInfo* bond = section_of("material.bond");
  ASSERT_NE(bond, nullptr);
  for (const KeyInfo& k : bond->keys) {
    if (k.name == "modulus") {
      EXPECT_EQ(k.default_text, "20000000000.0");
    } else if (k.name == "stiffness_ratio") {
      EXPECT_EQ(k.default_text, "2.5");
    } else if (k.name == "friction_angle") {
      EXPECT_EQ(k.rule, "in [0, 90)");
    }
  }
  const SectionInfo* solver = section_of("solver");
  ASSERT_NE(solver, nullptr);
  for (const KeyInfo& k : solver->keys)
    if (k.name == "guard_interval") {
      EXPECT_EQ(k.rule, "in [1, 1000000000000]");
    }
}

// FILE:LINE:COLUMN: KEY: RULE
void expect_one_format(const std::string& message, const std::string& file) {
  const std::regex format("^" +
                          std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                          R"(:[0-9]+:[0-9]+: [A-Za-z0-9_.\[\]-]+: .+$)");
  EXPECT_TRUE(std::regex_match(message, format)) << message;
}

TEST(ConfigSchema, OneErrorFormatEverywhere) {
  const fs::path dir = test_dir("config_schema_errors");
  const std::vector<std::string> bad = {
      "[material]\ndensity = -3\n",                 // a domain
      "[solver]\nsteps = 1.5\n",                    // a type
      "[packing]\nradus = 1\n",                     // an unknown key
      "[[wall]]\np1 = [0, 0]\np2 = [0, 0]\n",       // a rule between keys
      "[[dfn]]\nkind = \"single\"\nlength = -1\n",  // a [[dfn]] key
      "[[dfn]]\nkind = \"baecher\"\ncount = 3\nlength = { distribution = \"uniform\" }\n",
      "[[dfn]]\nkind = \"double\"\narrangement = \"stacked\"\nlength = 1\ngap = 0.1\n",
  };
  for (const std::string& text : bad) {
    const fs::path file = write_file(dir / "bad.toml", text);
    try {
      load_config_file(file.string());
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const ConfigError& e) {
      expect_one_format(e.what(), file.string());
      EXPECT_FALSE(e.key().empty()) << e.what();
      EXPECT_NE(e.position().line, 0u) << e.what();
    }
  }
  // A spec file of `dfn generate`, and a --set layer over a configuration.
  try {
    parse_dfn_spec_document("[[dfn]]\nkind = \"single\"\nlength = \"long\"\n", "spec.toml");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    expect_one_format(e.what(), "spec.toml");
  }
  try {
    Config c;
    KeyLocations where;
    apply_layers(c, {toml_assignment_layer("material.density = -3")}, &where);
    validate_config(c, KeyChecker("base", &where));
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    expect_one_format(e.what(), "--set material.density = -3");
  }
  // The program prints the same message.
  const fs::path file = write_file(dir / "cli.toml", "[material]\ndensity = -3\n");
  const auto r = testing::run_demdfn("validate " + file.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("demdfn: error: " + file.string() +
                                  ":2:11: material.density: expected a positive number"));
}

}  // namespace
}  // namespace demdfn
