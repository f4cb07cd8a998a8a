// The TOML run configuration: defaults, a full file, the resolved-config round trip, and one
// test per kind of error, each checking that the message names the file, the line, the key
// and the rule broken.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/config_parser.hpp"
#include "config/config_writer.hpp"
#include "config_fixtures.hpp"
#include "core/error.hpp"

namespace demdfn {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// The message of the Error that parsing `text` throws (a test failure if none is thrown).
std::string parse_error(std::string_view text, const std::string& name = "test.toml") {
  try {
    parse_config(text, name);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

std::string validate_error(const Config& config) {
  try {
    validate_config(config, "built.toml");
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return {};
}

// "test.toml:<line>:" then, further on, the key and the rule.
::testing::Matcher<std::string> names(int line, const std::string& key, const std::string& rule) {
  return AllOf(HasSubstr("test.toml:" + std::to_string(line) + ":"), HasSubstr(" " + key + ": "),
               HasSubstr(rule));
}

// A configuration in which every key differs from its default.
const std::string kFull = testing::full_model_config(R"(
[[wall]]
name = "bottom"
p1 = [0.0, 0.0]
p2 = [0.02, 0.0]
velocity = [0.0, 0.01]
friction = 0.1

[[wall]]
name = "top"
p1 = [0.0, 0.03]
p2 = [0.02, 0.03]
velocity = [0.0, -0.01]

[[grip]]
name = "lower"
x_min = 0.001
x_max = 0.019
y_min = 0.0
y_max = 0.002
velocity = [0.0, -0.02]

[output]
vtk_interval = 50
progress_interval = 25
)");

// ---------------------------------------------------------------------------------------
// Values

TEST(Config, EmptyFileGivesTheDefaults) {
  const Config c = parse_config("", "empty.toml");
  EXPECT_EQ(c, Config{});
  EXPECT_EQ(c.source, "empty.toml");
  EXPECT_EQ(c.sample.shape, SampleParams::Shape::rectangle);
  EXPECT_DOUBLE_EQ(c.sample.width, 0.1);
  EXPECT_DOUBLE_EQ(c.sample.thickness, 1.0);
  EXPECT_EQ(c.packing.kind, PackingParams::Kind::hexagonal);
  EXPECT_DOUBLE_EQ(c.packing.radius, 0.5e-3);
  EXPECT_DOUBLE_EQ(c.material.density, 2650.0);
  EXPECT_EQ(c.material.contact.stiffness.modulus, 20e9);
  EXPECT_EQ(c.material.contact.stiffness.stiffness_ratio, 2.5);
  EXPECT_FALSE(c.material.contact.stiffness.normal);
  EXPECT_FALSE(c.material.contact.stiffness.shear);
  EXPECT_EQ(c.material.bond.stiffness.modulus, 20e9);
  EXPECT_EQ(c.material.bond.stiffness.stiffness_ratio, 2.5);
  EXPECT_TRUE(c.material.bond.enabled);
  EXPECT_DOUBLE_EQ(c.material.bond.tensile_strength, 20e6);
  EXPECT_DOUBLE_EQ(c.material.bond.cohesion, 40e6);
  EXPECT_TRUE(c.walls.empty());
  EXPECT_TRUE(c.grips.empty());
  EXPECT_EQ(c.solver.steps, 1000u);
  EXPECT_DOUBLE_EQ(c.solver.damping, 0.7);
  EXPECT_DOUBLE_EQ(c.solver.safety, 0.8);
  EXPECT_FALSE(c.solver.time_step);
  EXPECT_EQ(c.output.vtk_interval, 0u);
}

TEST(Config, DefaultConfigIsValid) {
  EXPECT_NO_THROW(validate_config(Config{}, "default"));
}

TEST(Config, FullFileParsesToItsValues) {
  const Config c = parse_config(kFull, "full.toml");
  EXPECT_EQ(c.sample.shape, SampleParams::Shape::rectangle);
  EXPECT_EQ(c.sample.width, 0.02);
  EXPECT_EQ(c.sample.height, 0.03);
  EXPECT_EQ(c.sample.diameter, 0.05);
  EXPECT_EQ(c.sample.thickness, 0.5);
  EXPECT_EQ(c.packing.kind, PackingParams::Kind::polydisperse);
  EXPECT_EQ(c.packing.radius, 0.25e-3);
  EXPECT_EQ(c.packing.radius_ratio, 2.0);
  EXPECT_EQ(c.packing.seed, 42u);
  EXPECT_EQ(c.packing.bond_gap_tolerance, 0.01);
  EXPECT_EQ(c.material.density, 2500.0);
  const StiffnessInput& cs = c.material.contact.stiffness;
  EXPECT_FALSE(cs.modulus);
  EXPECT_FALSE(cs.stiffness_ratio);
  EXPECT_EQ(cs.normal, 1.5e9);
  EXPECT_EQ(cs.shear, 6e8);
  EXPECT_EQ(c.material.contact.friction, 0.6);
  const BondParams& b = c.material.bond;
  EXPECT_FALSE(b.enabled);
  EXPECT_EQ(b.stiffness.modulus, 30e9);
  EXPECT_EQ(b.stiffness.stiffness_ratio, 2.0);
  EXPECT_FALSE(b.stiffness.normal);
  EXPECT_EQ(b.tensile_strength, 10e6);
  EXPECT_EQ(b.cohesion, 25e6);
  EXPECT_EQ(b.friction_angle_deg, 30.0);
  EXPECT_EQ(b.radius_multiplier, 0.8);
  EXPECT_EQ(b.strength_scatter, BondParams::Scatter::weibull);
  EXPECT_EQ(b.weibull_modulus, 6.0);
  EXPECT_EQ(b.coefficient_of_variation, 0.2);
  EXPECT_EQ(b.scatter_seed, 7u);
  ASSERT_EQ(c.walls.size(), 2u);
  EXPECT_EQ(c.walls[0].name, "bottom");
  EXPECT_EQ(c.walls[0].p2, (Vec2{0.02, 0.0}));
  EXPECT_EQ(c.walls[0].velocity, (Vec2{0.0, 0.01}));
  EXPECT_EQ(c.walls[0].friction, 0.1);
  EXPECT_EQ(c.walls[1].name, "top");
  EXPECT_EQ(c.walls[1].p1, (Vec2{0.0, 0.03}));
  EXPECT_EQ(c.walls[1].friction, 0.0);
  ASSERT_EQ(c.grips.size(), 1u);
  EXPECT_EQ(c.grips[0].name, "lower");
  EXPECT_EQ(c.grips[0].x_min, 0.001);
  EXPECT_EQ(c.grips[0].x_max, 0.019);
  EXPECT_EQ(c.grips[0].y_max, 0.002);
  EXPECT_EQ(c.grips[0].velocity, (Vec2{0.0, -0.02}));
  EXPECT_EQ(c.solver.steps, 500u);
  EXPECT_EQ(c.solver.damping, 0.5);
  EXPECT_EQ(c.solver.safety, 0.5);
  EXPECT_EQ(c.solver.time_step, 1e-8);
  EXPECT_EQ(c.solver.skin, 0.2);
  EXPECT_EQ(c.solver.threads, 2);
  EXPECT_TRUE(c.solver.density_scaling);
  EXPECT_EQ(c.solver.guard_interval, 10u);
  EXPECT_EQ(c.output.vtk_interval, 50u);
  EXPECT_EQ(c.output.progress_interval, 25u);
}

TEST(Config, IntegersAreAcceptedAsFloats) {
  const Config c =
      parse_config("[sample]\nwidth = 1\nheight = 2\n[material]\ndensity = 3000\n", "t");
  EXPECT_EQ(c.sample.width, 1.0);
  EXPECT_EQ(c.sample.height, 2.0);
  EXPECT_EQ(c.material.density, 3000.0);
}

TEST(Config, ModulusFormKeepsTheDefaultOfTheHalfNotGiven) {
  const Config c = parse_config(
      "[material.contact]\nmodulus = 10e9\n[material.bond]\nstiffness_ratio = 1.5\n", "t");
  EXPECT_EQ(c.material.contact.stiffness.modulus, 10e9);
  EXPECT_EQ(c.material.contact.stiffness.stiffness_ratio, 2.5);
  EXPECT_EQ(c.material.bond.stiffness.modulus, 20e9);
  EXPECT_EQ(c.material.bond.stiffness.stiffness_ratio, 1.5);
}

TEST(Config, DirectStiffnessReplacesTheModulusForm) {
  const Config c =
      parse_config("[material.bond]\nnormal_stiffness = 4e13\nshear_stiffness = 1.6e13\n", "t");
  const StiffnessInput& s = c.material.bond.stiffness;
  EXPECT_FALSE(s.modulus);
  EXPECT_FALSE(s.stiffness_ratio);
  EXPECT_EQ(s.normal, 4e13);
  EXPECT_EQ(s.shear, 1.6e13);
}

TEST(Config, WallAndGripNamesDefaultToTheirIndex) {
  const Config c = parse_config(
      "[[wall]]\np1 = [0, 0]\np2 = [1, 0]\n[[wall]]\np1 = [0, 1]\np2 = [1, 1]\n"
      "[[grip]]\ny_min = 0\ny_max = 0.01\n",
      "t");
  ASSERT_EQ(c.walls.size(), 2u);
  EXPECT_EQ(c.walls[0].name, "wall0");
  EXPECT_EQ(c.walls[1].name, "wall1");
  ASSERT_EQ(c.grips.size(), 1u);
  EXPECT_EQ(c.grips[0].name, "grip0");
  EXPECT_EQ(c.grips[0].x_min, -1e300);
  EXPECT_EQ(c.grips[0].x_max, 1e300);
}

TEST(Config, LoadsAFileAndNamesItAsTheSource) {
  const std::filesystem::path dir = DEMDFN_TEST_OUTPUT;
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "config_load.toml").string();
  std::ofstream(path) << "[packing]\nradius = 1e-3\n";
  const Config c = load_config_file(path);
  EXPECT_EQ(c.source, path);
  EXPECT_EQ(c.packing.radius, 1e-3);
}

// ---------------------------------------------------------------------------------------
// Round trip

void expect_round_trip(const Config& c) {
  const std::string text = to_toml(c);
  Config back;
  ASSERT_NO_THROW(back = parse_config(text, "resolved.toml")) << text;
  EXPECT_EQ(back, c) << text;
  EXPECT_EQ(to_toml(back), to_toml([&] {
              Config named = c;
              named.source = "resolved.toml";
              return named;
            }()));
}

TEST(ConfigRoundTrip, Defaults) {
  expect_round_trip(Config{});
}

TEST(ConfigRoundTrip, FullFile) {
  expect_round_trip(parse_config(kFull, "full.toml"));
}

TEST(ConfigRoundTrip, DiscWithDirectStiffnessAndAwkwardValues) {
  Config c;
  c.sample.shape = SampleParams::Shape::disc;
  c.sample.diameter = 0.1 + 0.2;  // not exactly 0.3
  c.sample.thickness = 1.0 / 3.0;
  c.packing.kind = PackingParams::Kind::square;
  c.packing.radius = 1.2345678901234567e-4;
  c.packing.seed = std::uint64_t{1} << 62;
  c.material.contact.stiffness = StiffnessInput{std::nullopt, std::nullopt, 3e9, 7e9};
  c.material.bond.stiffness = StiffnessInput{std::nullopt, std::nullopt, 2e13, 8e12};
  c.material.bond.strength_scatter = BondParams::Scatter::normal;
  c.material.bond.friction_angle_deg = 89.999999999999986;
  c.solver.time_step = std::numeric_limits<double>::denorm_min();
  c.solver.damping = 0.0;
  c.solver.threads = 16;
  c.walls.push_back({"say \"hi\"\\ \t\xC3\xA9", {-0.0, 0.0}, {1e-3, 5e-324}, {0.0, -1.0}, 0.25});
  c.grips.push_back({"g", -1e300, 1e300, 0.0, 1e-3, {0.0, 3.0}});
  c.grips.push_back({"h", 0.0, 2e-2, 0.099, 0.1, {-0.5, 0.5}});
  expect_round_trip(c);
}

TEST(ConfigRoundTrip, ResolvedTextStatesEveryKey) {
  const std::string text = to_toml(Config{});
  for (const char* key : {"shape = ",
                          "width = ",
                          "height = ",
                          "diameter = ",
                          "thickness = ",
                          "type = ",
                          "radius = ",
                          "radius_ratio = ",
                          "seed = ",
                          "bond_gap_tolerance = ",
                          "density = ",
                          "modulus = ",
                          "stiffness_ratio = ",
                          "friction = ",
                          "enabled = ",
                          "tensile_strength = ",
                          "cohesion = ",
                          "friction_angle = ",
                          "radius_multiplier = ",
                          "strength_scatter = ",
                          "weibull_modulus = ",
                          "coefficient_of_variation = ",
                          "scatter_seed = ",
                          "steps = ",
                          "damping = ",
                          "safety = ",
                          "skin = ",
                          "threads = ",
                          "density_scaling = ",
                          "guard_interval = ",
                          "vtk_interval = ",
                          "progress_interval = "}) {
    EXPECT_THAT(text, HasSubstr(key));
  }
  EXPECT_THAT(text, HasSubstr("modulus = 20000000000.0"));
  EXPECT_THAT(text, HasSubstr("[material.bond]"));
}

// ---------------------------------------------------------------------------------------
// Errors: structure and types (found by the parser)

TEST(ConfigError, MissingFile) {
  try {
    load_config_file("no/such/dir/run.toml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "no/such/dir/run.toml: no such config file (check the path)");
  }
}

TEST(ConfigError, TomlSyntaxErrorHasItsPosition) {
  const std::string m = parse_error("[sample]\nwidth = 0.1\nheight 0.1\n");
  EXPECT_THAT(m, AllOf(HasSubstr("test.toml:3:"), HasSubstr("invalid TOML")));
}

TEST(ConfigError, DuplicateKeyIsASyntaxError) {
  EXPECT_THAT(parse_error("[sample]\nwidth = 0.1\nwidth = 0.2\n"),
              AllOf(HasSubstr("test.toml:3:"), HasSubstr("invalid TOML")));
}

TEST(ConfigError, UnknownKeySuggestsTheClosest) {
  const std::string m = parse_error("[packing]\ntype = \"square\"\nradus = 1e-3\n");
  EXPECT_THAT(m, names(3, "packing.radus", "unknown key (did you mean 'radius'?)"));
  EXPECT_THAT(m, HasSubstr("test.toml:3:1:"));
  EXPECT_THAT(m, HasSubstr("valid keys in [packing]: type, radius, radius_ratio"));
}

TEST(ConfigError, UnknownKeyFarFromAnyHasNoSuggestion) {
  const std::string m = parse_error("\n[solver]\nflux_capacitor = 1\n");
  EXPECT_THAT(m, names(3, "solver.flux_capacitor", "unknown key"));
  EXPECT_THAT(m, Not(HasSubstr("did you mean")));
}

TEST(ConfigError, UnknownTopLevelTable) {
  const std::string m = parse_error("[sample]\nwidth = 0.1\n\n[materail]\ndensity = 1\n");
  EXPECT_THAT(m, names(4, "materail", "unknown table (did you mean 'material'?)"));
  EXPECT_THAT(m, HasSubstr("valid top-level tables: sample, packing, material, wall, grip"));
}

TEST(ConfigError, UnknownSubTable) {
  EXPECT_THAT(parse_error("[material]\ndensity = 2000\n[material.bnod]\ncohesion = 1e6\n"),
              names(3, "material.bnod", "unknown table (did you mean 'bond'?)"));
}

TEST(ConfigError, UnknownKeyInAWall) {
  EXPECT_THAT(parse_error("[[wall]]\np1 = [0, 0]\np2 = [1, 0]\nvelocty = [0, 1]\n"),
              names(4, "wall[0].velocty", "did you mean 'velocity'?"));
}

TEST(ConfigError, StringWhereANumberIsExpected) {
  EXPECT_THAT(parse_error("[material]\ndensity = \"heavy\"\n"),
              names(2, "material.density", "expected a number, got \"heavy\""));
}

TEST(ConfigError, FloatWhereAnIntegerIsExpected) {
  EXPECT_THAT(parse_error("[solver]\nsteps = 1.5\n"),
              names(2, "solver.steps", "expected an integer, got 1.5"));
  EXPECT_THAT(parse_error("[solver]\nsteps = 1e3\n"),
              names(2, "solver.steps", "expected an integer, got 1000.0"));
}

TEST(ConfigError, NegativeCount) {
  EXPECT_THAT(parse_error("[packing]\nseed = -4\n"),
              names(2, "packing.seed", "expected an integer >= 0, got -4"));
}

TEST(ConfigError, NumberWhereABooleanIsExpected) {
  EXPECT_THAT(parse_error("[material.bond]\nenabled = 1\n"),
              names(2, "material.bond.enabled", "expected true or false, got 1"));
}

TEST(ConfigError, NumberWhereANameIsExpected) {
  EXPECT_THAT(parse_error("[[grip]]\nname = 3\ny_min = 0\ny_max = 1\n"),
              names(2, "grip[0].name", "expected a string, got 3"));
}

TEST(ConfigError, NonFiniteNumbers) {
  EXPECT_THAT(parse_error("[material]\ndensity = inf\n"),
              names(2, "material.density", "expected a finite number, got inf"));
  EXPECT_THAT(parse_error("[sample]\n\nwidth = nan\n"),
              names(3, "sample.width", "expected a finite number, got nan"));
  EXPECT_THAT(parse_error("[[wall]]\np1 = [0, -inf]\np2 = [1, 0]\n"),
              names(2, "wall[0].p1", "expected a finite number, got -inf"));
}

TEST(ConfigError, EnumNotInTheListNamesTheValidOnes) {
  EXPECT_THAT(parse_error("[sample]\nshape = \"square\"\n"),
              names(2, "sample.shape", "expected one of \"rectangle\", \"disc\", got \"square\""));
  EXPECT_THAT(parse_error("[packing]\ntype = \"hex\"\n"),
              names(2, "packing.type",
                    "expected one of \"hexagonal\", \"square\", \"polydisperse\", got \"hex\""));
  EXPECT_THAT(parse_error("[material.bond]\nstrength_scatter = 2\n"),
              names(2, "material.bond.strength_scatter",
                    "expected one of \"none\", \"weibull\", \"normal\", got 2"));
}

TEST(ConfigError, PointsNeedTwoNumbers) {
  EXPECT_THAT(parse_error("[[wall]]\np1 = [0.0]\np2 = [1, 0]\n"),
              names(2, "wall[0].p1", "expected an array of 2 numbers [x, y], got an array of 1"));
  EXPECT_THAT(parse_error("[[wall]]\np1 = [0, 0]\np2 = [1, 0, 0]\n"),
              names(3, "wall[0].p2", "expected an array of 2 numbers [x, y], got an array of 3"));
  EXPECT_THAT(parse_error("[[wall]]\np1 = [0, 0]\np2 = [1, 0]\nvelocity = 0.1\n"),
              names(4, "wall[0].velocity", "expected an array of 2 numbers [x, y], got 0.1"));
  EXPECT_THAT(parse_error("[[wall]]\np1 = [0, \"a\"]\np2 = [1, 0]\n"),
              names(2, "wall[0].p1", "expected a number, got \"a\""));
}

TEST(ConfigError, WallNeedsItsEndPoints) {
  EXPECT_THAT(parse_error("[solver]\nsteps = 1\n[[wall]]\nname = \"top\"\np1 = [0, 0]\n"),
              names(3, "wall[0].p2", "missing required key"));
}

TEST(ConfigError, GripNeedsItsBand) {
  EXPECT_THAT(parse_error("[[grip]]\ny_max = 0.1\n"),
              names(1, "grip[0].y_min", "missing required key"));
}

TEST(ConfigError, SingleTableWhereBlocksAreExpected) {
  EXPECT_THAT(parse_error("[sample]\n[wall]\np1 = [0, 0]\n"),
              names(2, "wall",
                    "expected an array of tables (one [[wall]] block each), got a single table"));
}

TEST(ConfigError, ValueWhereATableIsExpected) {
  EXPECT_THAT(parse_error("sample = 3\n"), names(1, "sample", "expected a table [sample], got 3"));
}

// ---------------------------------------------------------------------------------------
// Errors: value rules (found by the validator, at the position the parser recorded)

struct RangeCase {
  const char* text;
  int line;
  const char* key;
  const char* rule;
};

void PrintTo(const RangeCase& c, std::ostream* os) {
  *os << c.key;
}

// "3_material_bond_cohesion": the case index, then its key.
std::string case_name(const ::testing::TestParamInfo<RangeCase>& info) {
  std::string name = std::to_string(info.index) + "_" + info.param.key;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

class ConfigRangeError : public ::testing::TestWithParam<RangeCase> {};

TEST_P(ConfigRangeError, NamesFileLineKeyAndRule) {
  const RangeCase& c = GetParam();
  SCOPED_TRACE(c.text);
  EXPECT_THAT(parse_error(c.text), names(c.line, c.key, c.rule));
}

INSTANTIATE_TEST_SUITE_P(
    Config, ConfigRangeError,
    ::testing::Values(
        RangeCase{"[packing]\nradius = 0\n", 2, "packing.radius",
                  "expected a positive number (m), got 0"},
        RangeCase{"[packing]\nradius = -1e-3\n", 2, "packing.radius",
                  "expected a positive number (m), got -0.001"},
        RangeCase{"\n[material]\ndensity = -3\n", 3, "material.density",
                  "expected a positive number (kg/m^3), got -3"},
        RangeCase{"[material.contact]\nmodulus = 0\n", 2, "material.contact.modulus",
                  "expected a positive number (Pa), got 0"},
        RangeCase{"[material.bond]\nmodulus = -2e9\n", 2, "material.bond.modulus",
                  "expected a positive number (Pa), got -2000000000"},
        RangeCase{"[material.bond]\nstiffness_ratio = 0\n", 2, "material.bond.stiffness_ratio",
                  "expected a positive number (kn/ks), got 0"},
        RangeCase{"[material.contact]\nnormal_stiffness = 1e9\nshear_stiffness = -1\n", 3,
                  "material.contact.shear_stiffness", "expected a positive number (N/m), got -1"},
        RangeCase{"[material.bond]\nnormal_stiffness = 0\nshear_stiffness = 1e12\n", 2,
                  "material.bond.normal_stiffness", "expected a positive number (Pa/m), got 0"},
        RangeCase{"[solver]\ndamping = 1\n", 2, "solver.damping", "expected a number in [0, 1)"},
        RangeCase{"[solver]\ndamping = -0.1\n", 2, "solver.damping", "got -0.1"},
        RangeCase{"[solver]\nsafety = 0\n", 2, "solver.safety", "expected a number in (0, 1]"},
        RangeCase{"[solver]\nsafety = 1.5\n", 2, "solver.safety", "got 1.5"},
        RangeCase{"[material.contact]\nfriction = -0.5\n", 2, "material.contact.friction",
                  "expected a number >= 0 (Coulomb coefficient), got -0.5"},
        RangeCase{"[[wall]]\np1 = [0, 0]\np2 = [1, 0]\nfriction = -1\n", 4, "wall[0].friction",
                  "expected a number >= 0"},
        RangeCase{"[material.bond]\ntensile_strength = 0\n", 2, "material.bond.tensile_strength",
                  "expected a positive number (Pa), got 0"},
        RangeCase{"[material.bond]\ncohesion = -1e6\n", 2, "material.bond.cohesion",
                  "expected a positive number (Pa), got -1000000"},
        RangeCase{"[material.bond]\nfriction_angle = 90\n", 2, "material.bond.friction_angle",
                  "expected a number in [0, 90) (degrees), got 90"},
        RangeCase{"[material.bond]\nradius_multiplier = 0\n", 2, "material.bond.radius_multiplier",
                  "expected a number in (0, 1]"},
        RangeCase{"[material.bond]\nradius_multiplier = 1.2\n", 2,
                  "material.bond.radius_multiplier", "got 1.2"},
        RangeCase{"[material.bond]\nweibull_modulus = 0\n", 2, "material.bond.weibull_modulus",
                  "expected a positive number"},
        RangeCase{"[material.bond]\ncoefficient_of_variation = -0.1\n", 2,
                  "material.bond.coefficient_of_variation", "expected a number >= 0"},
        RangeCase{"[sample]\nthickness = 0\n", 2, "sample.thickness",
                  "expected a positive number (m), got 0"},
        RangeCase{"[packing]\ntype = \"polydisperse\"\nradius_ratio = 0.9\n", 3,
                  "packing.radius_ratio", "expected a number >= 1 (r_max/r_min), got 0.9"},
        RangeCase{"[packing]\nbond_gap_tolerance = -1e-3\n", 2, "packing.bond_gap_tolerance",
                  "expected a number >= 0"},
        RangeCase{"[solver]\ntime_step = 0\n", 2, "solver.time_step",
                  "expected a positive number (s), got 0"},
        RangeCase{"[solver]\ntime_step = -1e-8\n", 2, "solver.time_step", "got -1e-08"},
        RangeCase{"[solver]\nthreads = -1\n", 2, "solver.threads",
                  "expected an integer in [0, 1024] (0: OpenMP default), got -1"},
        RangeCase{"[solver]\nskin = 0\n", 2, "solver.skin", "expected a positive number"},
        RangeCase{"[solver]\nguard_interval = 0\n", 2, "solver.guard_interval",
                  "expected an integer in [1, 1000000000000] (steps between divergence checks), "
                  "got 0"},
        RangeCase{"[solver]\nsteps = 1000000000001\n", 2, "solver.steps",
                  "expected an integer in [0, 1000000000000] (steps), got 1000000000001"}),
    case_name);

TEST(ConfigError, RectangleSmallerThanOneParticle) {
  EXPECT_THAT(
      parse_error("[packing]\nradius = 1e-3\n[sample]\nwidth = 0.1\nheight = 1.5e-3\n"),
      names(5, "sample.height",
            "the sample is smaller than one particle: expected at least 2 * packing.radius = "
            "0.002 m, got 0.0015"));
}

TEST(ConfigError, PolydisperseUsesTheLargestRadius) {
  // Mean radius 1 mm with r_max/r_min = 3: r_max = 1.5 mm, so 2.5 mm is too narrow although it
  // exceeds two mean radii.
  const std::string text =
      "[packing]\ntype = \"polydisperse\"\nradius = 1e-3\nradius_ratio = 3\n"
      "[sample]\nwidth = 2.5e-3\nheight = 0.1\n";
  EXPECT_THAT(parse_error(text), names(6, "sample.width", "expected at least 2 * r_max = 0.003 m"));
}

TEST(ConfigError, DiscSmallerThanOneParticle) {
  EXPECT_THAT(parse_error("[sample]\nshape = \"disc\"\ndiameter = 0.5e-3\n"),
              names(3, "sample.diameter", "smaller than one particle"));
}

TEST(ConfigError, SampleSizeRuleFallsBackToTheRadiusWhenTheSizeIsDefault) {
  EXPECT_THAT(parse_error("[packing]\nradius = 0.06\n"),
              names(2, "sample.width", "smaller than one particle"));
}

TEST(ConfigError, WallWithCoincidentEndPoints) {
  EXPECT_THAT(parse_error("[[wall]]\nname = \"top\"\np1 = [0.0, 0.1]\np2 = [0, 0.1]\n"),
              names(4, "wall[0].p2", "a wall needs two distinct end points"));
}

TEST(ConfigError, GripWithAnEmptyBand) {
  EXPECT_THAT(parse_error("[[grip]]\nname = \"top\"\ny_min = 0.1\ny_max = 0.1\n"),
              names(3, "grip[0].y_min", "expected y_min < y_max = 0.1 m"));
  EXPECT_THAT(parse_error("[[grip]]\ny_min = 0\ny_max = 0.1\nx_max = -1\nx_min = 2\n"),
              names(5, "grip[0].x_min", "expected x_min < x_max = -1 m"));
}

TEST(ConfigError, MixingStiffnessForms) {
  const std::string m = parse_error(
      "[material.contact]\nmodulus = 20e9\nfriction = 0.5\nnormal_stiffness = 1e9\n"
      "shear_stiffness = 4e8\n");
  EXPECT_THAT(m, names(4, "material.contact.normal_stiffness",
                       "cannot be combined with material.contact.modulus"));
  EXPECT_THAT(m, HasSubstr("not both forms"));
  EXPECT_THAT(parse_error("[material.bond]\nstiffness_ratio = 2\nshear_stiffness = 4e8\n"),
              names(3, "material.bond.shear_stiffness",
                    "cannot be combined with material.bond.stiffness_ratio"));
}

TEST(ConfigError, HalfADirectStiffness) {
  EXPECT_THAT(parse_error("[material.bond]\nnormal_stiffness = 1e13\n"),
              names(2, "material.bond.shear_stiffness", "missing"));
}

TEST(ConfigError, DensityScalingNeedsATimeStep) {
  EXPECT_THAT(parse_error("[solver]\nsteps = 10\ndensity_scaling = true\n"),
              names(3, "solver.density_scaling", "set solver.time_step"));
  EXPECT_NO_THROW(parse_config("[solver]\ndensity_scaling = true\ntime_step = 1e-7\n", "t"));
}

TEST(ConfigError, DuplicateWallNames) {
  EXPECT_THAT(parse_error("[[wall]]\nname = \"a\"\np1 = [0, 0]\np2 = [1, 0]\n"
                          "[[wall]]\nname = \"a\"\np1 = [0, 1]\np2 = [1, 1]\n"),
              names(6, "wall[1].name", "duplicate name \"a\""));
}

TEST(ConfigError, MessageUsesTheGivenSourceName) {
  EXPECT_THAT(parse_error("[material]\ndensity = 0\n", "runs/hex.toml"),
              HasSubstr("runs/hex.toml:2:11: material.density: expected a positive number"));
}

TEST(ConfigError, ValidateConfigChecksConfigsBuiltInCode) {
  Config c;
  c.material.bond.tensile_strength = -5.0;
  EXPECT_EQ(validate_error(c),
            "built.toml: material.bond.tensile_strength: expected a positive number (Pa), got -5");
  c = Config{};
  c.material.contact.stiffness.normal = 1e9;  // now mixed with the default modulus
  EXPECT_THAT(validate_error(c),
              HasSubstr("material.contact.normal_stiffness: cannot be combined"));
  c = Config{};
  c.solver.damping = std::nan("");
  EXPECT_THAT(validate_error(c), HasSubstr("solver.damping: expected a number in [0, 1)"));
  c = Config{};
  c.packing.seed = ~std::uint64_t{0};
  EXPECT_THAT(validate_error(c),
              HasSubstr("packing.seed: expected an integer <= 9223372036854775807"));
}

// Damaged input of any kind is a demdfn::Error, never a crash or another exception.
TEST(ConfigError, MutatedInputsGiveErrorsOnly) {
  std::mt19937_64 rng(12345);
  const std::string original(kFull);
  const std::string alphabet = "[]=\"'.,#\n 0123456789e-+_abcxyz{}";
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0:
          text.erase(at, 1 + rng() % 8);
          break;
        case 1:
          text.insert(at, 1, alphabet[rng() % alphabet.size()]);
          break;
        default:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
      }
      if (text.empty()) text.push_back('x');
    }
    try {
      const Config c = parse_config(text, "mutated.toml");
      EXPECT_EQ(parse_config(to_toml(c), "mutated.toml"), c);
    } catch (const Error& e) {
      EXPECT_THAT(std::string(e.what()), HasSubstr("mutated.toml"));
    }
  }
}

// ---------------------------------------------------------------------------------------
// The shipped examples

TEST(ConfigExamples, EveryExampleParses) {
  const std::filesystem::path dir = std::filesystem::path(DEMDFN_SOURCE_DIR) / "examples";
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    Config c;
    EXPECT_NO_THROW(c = load_config_file(file.string()));
    expect_round_trip(c);
  }
}

}  // namespace
}  // namespace demdfn

namespace demdfn {
namespace {

// ---------------------------------------------------------------------------------------
// Keys of the error statistics and of the loading axis

TEST(Config, GridPhasesLayoutEstimatorAndLoadingAxis) {
  const Config d = parse_config("", "empty.toml");
  EXPECT_EQ(d.measure.grid_phases, 16u);
  EXPECT_EQ(d.measure.layout, MeasureParams::Layout::square);
  EXPECT_EQ(d.measure.length_estimator, MeasureParams::LengthEstimator::deficit_profile);
  EXPECT_EQ(d.test.loading_axis_deg, 90.0);
  const Config c = parse_config(
      "[measure]\ngrid_phases = 4\nlayout = \"hexagonal\"\nlength_estimator = \"extent\"\n"
      "[test]\ntype = \"compression\"\nloading_axis = \"x\"\n",
      "keys.toml");
  EXPECT_EQ(c.measure.grid_phases, 4u);
  EXPECT_EQ(c.measure.layout, MeasureParams::Layout::hexagonal);
  EXPECT_EQ(c.measure.length_estimator, MeasureParams::LengthEstimator::extent);
  EXPECT_EQ(c.test.loading_axis_deg, 0.0);
  EXPECT_EQ(parse_config("[test]\nloading_axis = \"y\"\n", "y.toml").test.loading_axis_deg, 90.0);
  EXPECT_EQ(parse_config("[test]\nloading_axis = 30\n", "a.toml").test.loading_axis_deg, 30.0);
  EXPECT_EQ(parse_config(to_toml(c), "again.toml"), c);
}

TEST(ConfigError, GridPhasesLayoutEstimatorAndLoadingAxis) {
  EXPECT_THAT(parse_error("[measure]\ngrid_phases = 0\n"),
              names(2, "measure.grid_phases",
                    "expected an integer from 1 to 4096 (grids per window size), got 0"));
  EXPECT_THAT(
      parse_error("[measure]\nlayout = \"triangular\"\n"),
      names(2, "measure.layout", "expected one of \"square\", \"hexagonal\", got \"triangular\""));
  EXPECT_THAT(parse_error("[measure]\nlength_estimator = \"ends\"\n"),
              names(2, "measure.length_estimator",
                    "expected one of \"deficit-profile\", \"extent\", \"centres\", got \"ends\""));
  EXPECT_THAT(parse_error("[measure]\nlayout = \"hexagonal\"\nextraction = \"skeleton\"\n"),
              HasSubstr("measure.layout"));
  EXPECT_THAT(parse_error("[test]\nloading_axis = \"z\"\n"),
              names(2, "test.loading_axis",
                    "expected \"x\", \"y\" or an angle in degrees from x, got \"z\""));
  EXPECT_THAT(
      parse_error("[test]\nloading_axis = 200\n"),
      names(2, "test.loading_axis", "expected a number in [0, 180) (degrees from x), got 200"));
  EXPECT_THAT(parse_error("[test]\ntype = \"tension\"\nloading_axis = 30\n"),
              HasSubstr("test.grip_lateral_free = false"));
}

}  // namespace
}  // namespace demdfn
