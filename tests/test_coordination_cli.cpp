// `demdfn measure` and `demdfn invert` on a saved state of a cracked hexagonal sample:
// the map files, the JSON with global numbers and the inversion, the sweep files, and the
// errors for contradictory or missing options.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "coupling/fracture_coupling.hpp"
#include "dfn/fracture_io.hpp"
#include "io/binary_stream.hpp"
#include "io/checkpoint.hpp"
#include "model_fixtures.hpp"

namespace demdfn {
namespace {

std::filesystem::path cracked_state(const std::filesystem::path& dir) {
  Model m =
      build_model(testing::lattice_config(PackingParams::Kind::hexagonal, 0.03, 0.02, 0.5e-3));
  FractureSet truth;
  truth.fractures.push_back(make_segment_fracture({0.0151, 0.01013}, 0.012, 0.0, 4));
  couple_fractures(m, truth);
  BinaryWriter w;
  m.save(w);
  write_checkpoint((dir / "state.bin").string(), {}, w.bytes());
  testing::write_file(dir / "dfn.csv", format_fractures(truth, FractureFormat::csv));
  return dir;
}

TEST(CoordinationCli, MeasureWritesMapAndInversion) {
  const auto dir = cracked_state(testing::test_dir("coordination_cli_measure"));
  const auto r = testing::run_demdfn(
      fmt::format("measure {} --window-ratio 0.8 --fractures {} --out {}", dir.string(),
                  (dir / "dfn.csv").string(), (dir / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"coordination_map.csv", "coordination_map.png", "coordination_map.vti",
                        "coordination.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  const auto j = nlohmann::json::parse(testing::read_file(dir / "out" / "coordination.json"));
  EXPECT_EQ(j["rule"], "paper");
  EXPECT_LT(j["global"]["itasca"].get<double>(), 6.0);
  ASSERT_EQ(j["inversion"]["fractures"].size(), 1u);
  EXPECT_EQ(j["inversion"]["fractures"][0]["status"], "matched");
  EXPECT_EQ(j["inversion"]["cracks"][0]["fracture_ids"][0], 4);
}

TEST(CoordinationCli, InvertWritesTheSweep) {
  const auto dir = cracked_state(testing::test_dir("coordination_cli_invert"));
  const auto r = testing::run_demdfn(fmt::format(
      "invert {} --ratios 0.6 1.0 1.6 --fractures {} --out {}", (dir / "state.bin").string(),
      (dir / "dfn.csv").string(), (dir / "out").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "window_sweep.png"));
  const auto j = nlohmann::json::parse(testing::read_file(dir / "out" / "window_sweep.json"));
  EXPECT_EQ(j["points"].size(), 3u);
  EXPECT_TRUE(j.contains("optimal_ratio_knee"));
}

TEST(CoordinationCli, BadOptionsFail) {
  const auto dir = cracked_state(testing::test_dir("coordination_cli_errors"));
  const auto both = testing::run_demdfn(fmt::format(
      "measure {} --window 1e-3 --window-ratio 1 --out {}", dir.string(), (dir / "o").string()));
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.output.find("exactly one of --window and --window-ratio"), std::string::npos);
  const auto rule = testing::run_demdfn(fmt::format("measure {} --window 1e-3 --rule nope --out {}",
                                                    dir.string(), (dir / "o").string()));
  EXPECT_EQ(rule.exit_code, 1);
  EXPECT_NE(rule.output.find("unknown rule"), std::string::npos);
  const auto nodfn =
      testing::run_demdfn(fmt::format("invert {} --out {}", dir.string(), (dir / "o").string()));
  EXPECT_EQ(nodfn.exit_code, 1);
}

}  // namespace
}  // namespace demdfn
