// Golden data: the state hashes of the shipped examples (at 1 and 2 threads) and of the quick
// paper study's models, run through the program as a user runs them, against
// tests/golden/state_hashes.csv. They pin the bits of the whole pipeline (packing, bonds,
// coupling, lab tests, kernels), so that refactorings and kernel paths can be checked to change
// nothing. (Release only: scripts/test.sh leaves GoldenHashes out of the sanitizer pass.)
// The suite runs once on the best kernel path of the processor and once on each path forced
// through DEMDFN_ISA (tests/CMakeLists.txt), which the program inherits, at 2 threads; a
// forced path this processor does not run, or the best one (the unforced pass runs it), is
// skipped.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_support.hpp"
#include "core/instruction_set.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::run_demdfn;
using testing::test_dir;

std::map<std::string, std::string> golden_hashes() {
  std::map<std::string, std::string> hashes;
  std::istringstream in(read_file(fs::path(DEMDFN_SOURCE_DIR) / "tests/golden/state_hashes.csv"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto comma = line.find(',');
    hashes[line.substr(0, comma)] = line.substr(comma + 1);
  }
  return hashes;
}

std::string state_hash_of(const fs::path& summary) {
  return nlohmann::json::parse(read_file(summary))["state_hash"].get<std::string>();
}

const char* forced_path() {
  const char* forced = std::getenv("DEMDFN_ISA");
  return forced && *forced ? forced : nullptr;
}

// Why a pass on the path DEMDFN_ISA forces is skipped: this processor does not run it, or it
// is the path the unforced pass takes (the best one here), which that pass checks already.
std::string forced_pass_skipped() {
  const char* forced = forced_path();
  if (!forced) return {};
  const auto set = instruction_set_from_name(forced);
  if (set && !instruction_set_runs_here(*set))
    return std::string("DEMDFN_ISA=") + forced + ": this processor lacks " +
           instruction_set_needs(*set);
  InstructionSet best = InstructionSet::portable;  // all_instruction_sets: narrow to wide
  for (InstructionSet s : all_instruction_sets())
    if (instruction_set_runs_here(s)) best = s;
  if (set && *set == best)
    return std::string("DEMDFN_ISA=") + forced + ": the best path here, checked by GoldenHashes";
  return {};
}

// Output folders apart for each forced path: ctest runs the passes at the same time.
std::string folder(const std::string& name) {
  const char* forced = forced_path();
  return forced ? name + "_" + forced : name;
}

class GoldenExample : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (const std::string missing = forced_pass_skipped(); !missing.empty())
      GTEST_SKIP() << missing;
  }
};

class GoldenHashes : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const std::string missing = forced_pass_skipped(); !missing.empty())
      GTEST_SKIP() << missing;
  }
};

TEST_P(GoldenExample, StateHashMatchesAtOneAndTwoThreads) {
  const std::string name = GetParam();
  const auto golden = golden_hashes();
  ASSERT_TRUE(golden.count("example/" + name)) << name;
  // The unforced pass runs 1 and 2 threads; a forced path 2 only (its kernels run in chunks
  // there, and the golden hash is the 1-thread one), at half the cost.
  const std::vector<int> thread_counts =
      forced_path() ? std::vector<int>{2} : std::vector<int>{1, 2};
  for (int threads : thread_counts) {
    const fs::path out = test_dir(folder("golden_" + name + "_" + std::to_string(threads)));
    const auto r =
        run_demdfn("run " + std::string(DEMDFN_SOURCE_DIR) + "/examples/" + name + ".toml --out " +
                   out.string() + " --threads " + std::to_string(threads));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(state_hash_of(out / "summary.json"), golden.at("example/" + name))
        << name << " at " << threads << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(GoldenHashes, GoldenExample,
                         ::testing::Values("hex_compression_small", "hex_tension_grips",
                                           "image_dfn_compression", "paper_single_crack_tension",
                                           "polydisperse_disc"));

TEST_F(GoldenHashes, QuickPaperStudyModels) {
  const fs::path out = test_dir(folder("golden_quick_study"));
  const auto r = run_demdfn("study paper --quick --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::size_t checked = 0;
  for (const auto& [scenario, hash] : golden_hashes()) {
    if (scenario.rfind("quick/", 0) != 0) continue;
    const std::string rest = scenario.substr(6);
    const auto slash = rest.find('/');
    const fs::path summary =
        out / rest.substr(0, slash) / "models" / rest.substr(slash + 1) / "summary.json";
    ASSERT_TRUE(fs::exists(summary)) << summary;
    EXPECT_EQ(state_hash_of(summary), hash) << scenario;
    ++checked;
  }
  EXPECT_EQ(checked, 9u);
}

}  // namespace
}  // namespace demdfn
