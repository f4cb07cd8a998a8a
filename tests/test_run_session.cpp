// The library entry points of the Python API: a run stepped by its caller (job/run_state.hpp)
// gives the program's bits, in chunks and across its checkpoints; configs and [[dfn]] spec
// documents read from trees equal those read from TOML text.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "config/config_error.hpp"
#include "config/config_parser.hpp"
#include "config/dfn_spec_file.hpp"
#include "config/toml_reader.hpp"
#include "job/run_job.hpp"
#include "job/run_state.hpp"
#include "model_fixtures.hpp"

namespace demdfn {
namespace {

using testing::test_dir;

// A small tension test with a crack: the test's drive, its stages and a fracture all matter.
Config session_config() {
  Config c = testing::lattice_config(PackingParams::Kind::hexagonal, 0.02, 0.02, 0.5e-3);
  c.solver.steps = 600;
  c.test.kind = TestParams::Kind::tension;
  c.stages = {{"initial", StageParams::Kind::initial, 0.0}};
  DfnSpec crack;
  crack.kind = DfnSpec::Kind::single;
  crack.single.length = 0.008;
  crack.single.dip_deg = 30.0;
  c.dfn = {crack};
  validate_config(c, "session test");
  return c;
}

std::uint64_t program_hash(const Config& c, const std::string& name) {
  RunJobOptions o;
  o.out = test_dir(name);
  o.progress = false;
  return run_job(c, o).state_hash;
}

TEST(RunSession, StepsToTheProgramsBitsInAnyChunks) {
  const Config c = session_config();
  const std::uint64_t expected = program_hash(c, "session_program");
  RunSession whole(c, test_dir("session_images"));
  whole.advance_to(c.solver.steps);
  EXPECT_EQ(whole.state().model.state_hash(), expected);
  EXPECT_GT(whole.state().coupling.removed_links, 0u);
  ASSERT_EQ(whole.stages().size(), 1u);
  EXPECT_EQ(whole.stages()[0].name, "initial");
  RunSession chunks(c, test_dir("session_images"));
  for (std::uint64_t s : {1u, 77u, 300u, 301u, 600u}) chunks.advance_to(s);
  EXPECT_EQ(chunks.state().model.state_hash(), expected);
  EXPECT_EQ(chunks.state().model.step_count, c.solver.steps);
}

TEST(RunSession, CheckpointsContinueBitForBitHereAndInTheProgram) {
  const Config c = session_config();
  const std::uint64_t expected = program_hash(c, "session_program_2");
  const auto dir = test_dir("session_checkpoint");
  RunSession first(c, dir);
  first.advance_to(250);
  first.checkpoint((dir / "checkpoint.bin").string());
  RunSession resumed(c, dir, (dir / "checkpoint.bin").string());
  EXPECT_EQ(resumed.state().model.step_count, 250u);
  EXPECT_EQ(resumed.state().coupling.removed_links, first.state().coupling.removed_links);
  resumed.advance_to(c.solver.steps);
  EXPECT_EQ(resumed.state().model.state_hash(), expected);
  // a checkpoint of another config is refused
  Config other = c;
  other.solver.steps = 601;
  EXPECT_THROW(RunSession(other, dir, (dir / "checkpoint.bin").string()), Error);
}

TEST(ConfigFromTree, EqualsTheTextsConfigAndNamesKeysWithoutPositions) {
  const std::string text =
      "[sample]\nwidth = 0.03\n[packing]\nradius = 6e-4\n[solver]\nsteps = 12\n";
  EXPECT_EQ(config_from_tree(read_toml(text, "t"), "t"), parse_config(text, "t"));
  ConfigValue root = ConfigValue::table();
  root.table_at("material").set("density", ConfigValue::of(-3.0));
  try {
    config_from_tree(root, "<dict>");
    FAIL() << "a negative density was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "material.density");
    EXPECT_EQ(e.position().line, 0u);
    EXPECT_EQ(std::string(e.what()), "<dict>: material.density: " + e.rule());
  }
}

TEST(DfnSpecDocument, FromATreeEqualsFromText) {
  const std::string text =
      "[domain]\nrectangle = [0.0, 0.0, 0.1, 0.1]\n[[dfn]]\nkind = \"single\"\nlength = 0.03\n"
      "dip = 30.0\n";
  const DfnSpecFile a = parse_dfn_spec_document(text, "s");
  const DfnSpecFile b = dfn_spec_document(read_toml(text, "s"), "s");
  ASSERT_EQ(a.entries.size(), 1u);
  EXPECT_EQ(a.entries, b.entries);
  ConfigValue root = ConfigValue::table();
  EXPECT_THROW(dfn_spec_document(root, "s"), ConfigError);  // no [[dfn]] entry
}

}  // namespace
}  // namespace demdfn
