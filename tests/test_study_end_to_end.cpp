// `demdfn study paper --quick` end to end through the program, as a user runs it: the output
// structure, the physically necessary facts (the intact matrix reads 6, the smallest windows
// find the crack's length with a small error, the crack is found where it was put), the
// report's figures exist, and a rerun reuses every finished model. Also the two case studies
// on the real FracPaQ files, and an interrupted study that resumes to the same results.
// (Release only: scripts/test.sh leaves the StudyEndToEnd tests out of the sanitizer pass.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.hpp"
#include "imaging_test_support.hpp"
#include "json_support.hpp"
#include "study/model_queue.hpp"
#include "study/study.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::read_json;
using testing::run_demdfn;
using testing::test_dir;

// Every ![..](file) of a report exists, relative to the report.
void expect_figures_exist(const fs::path& report) {
  const std::string md = read_file(report);
  const std::regex image(R"(!\[[^\]]*\]\(([^)]+)\))");
  std::size_t n = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), image); it != std::sregex_iterator();
       ++it, ++n)
    EXPECT_TRUE(fs::exists(report.parent_path() / (*it)[1].str()))
        << report << ": " << (*it)[1].str();
  EXPECT_GT(n, 0u) << report << " shows no figure";
}

// (One test: ctest runs each test in its own process, and the checks share one study run.)
void expect_every_output(const fs::path& dir) {
  for (const char* f : {"REPORT.md", "summary.json", "optimal_windows.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  for (const char* study : {"single-crack", "double-crack", "case-1", "case-2"}) {
    const fs::path d = dir / study;
    for (const char* f : {"REPORT.md", "summary.json", "base_config.toml", "error_curves.csv",
                          "optimal_windows.csv", "models.csv"})
      EXPECT_TRUE(fs::exists(d / f)) << study << "/" << f;
    expect_figures_exist(d / "REPORT.md");
    const nlohmann::json s = read_json(d / "summary.json");
    EXPECT_EQ(s["failed"].get<int>(), 0) << study;
  }
  expect_figures_exist(dir / "REPORT.md");
  EXPECT_EQ(read_json(dir / "summary.json")["studies"].size(), 4u);
  // Every map of every sweep is a draw: 16 grid phases per window size and stage.
  const std::string draws = read_file(dir / "single-crack" / "error_draws.csv");
  const std::string curves = read_file(dir / "single-crack" / "error_curves.csv");
  const auto lines = [](const std::string& t) { return std::count(t.begin(), t.end(), '\n'); };
  EXPECT_EQ(lines(draws) - 1, 16 * (lines(curves) - 1));
  EXPECT_NE(curves.find("dfn_error_p10"), std::string::npos);
  EXPECT_NE(read_file(dir / "optimal_windows.csv").find("optimal_ratio_lo"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "single-crack" / "figures" / "optimal_projection_single.png"));
  EXPECT_GT(read_json(dir / "summary.json")["measure_cpu_seconds"].get<double>(), 0.0);
}

void expect_single_cracks_found(const fs::path& dir) {
  const std::vector<std::pair<const char*, double>> models{{"single_L15_dip0", 0.0},
                                                           {"single_L15_dip30", 30.0},
                                                           {"single_L25_dip0", 0.0},
                                                           {"single_L25_dip30", 30.0}};
  for (const auto& [model, dip] : models) {
    const nlohmann::json sweep = read_json(dir / "single-crack" / "models" / model / "stages" /
                                           "initial" / "window_sweep.json");
    const auto& smallest = sweep["points"][0];
    EXPECT_DOUBLE_EQ(smallest["matrix_value"].get<double>(), 6.0)
        << model;  // intact hexagonal matrix
    // The inserted crack is matched with a small length error, and every crack read from the
    // map lies on it: within 1.5 mm of its line and within its extent (it was put through the
    // middle of the 50 mm sample). A dipping crack may come out in pieces along its line.
    // At R_w/2R = 0.5 a window holds about one disk and a dipping crack falls apart into
    // pieces on some grid phases (mean error about 0.2); from 0.8 up it is resolved, and the
    // deficit-profile estimator reads its length to a few per cent (mean over 16 phases).
    EXPECT_LT(smallest["dfn_relative_length_error"].get<double>(), dip == 0.0 ? 0.1 : 0.3) << model;
    ASSERT_NEAR(sweep["points"][1]["ratio"].get<double>(), 0.8, 1e-9);
    EXPECT_LT(sweep["points"][1]["dfn_relative_length_error"].get<double>(), 0.05) << model;
    EXPECT_EQ(smallest["missed_fracture_ids"].size(), 0u) << model;
    EXPECT_EQ(smallest["false_positive_cracks"].size(), 0u) << model;
    const double length = smallest["true_total_length_m"].get<double>();
    const double c = std::cos(dip * M_PI / 180.0), s = std::sin(dip * M_PI / 180.0);
    ASSERT_GE(smallest["cracks"].size(), 1u) << model;
    for (const auto& crack : smallest["cracks"]) {
      const double dx = crack["x"].get<double>() - 0.025, dy = crack["y"].get<double>() - 0.025;
      EXPECT_LT(std::abs(-s * dx + c * dy), 1.5e-3)
          << model << ": a crack off the line at " << crack.dump();
      EXPECT_LT(std::abs(c * dx + s * dy), 0.5 * length + 1e-3)
          << model << ": a crack beyond the tips";
    }
  }
  // The study's statistics carry the same numbers: errors of the windows below R_w/2R = 1.
  const nlohmann::json s = read_json(dir / "single-crack" / "summary.json");
  EXPECT_LT(s["statistics"]["single"]["error_below_1_median"].get<double>(), 0.2);
}

void expect_double_cracks_found(const fs::path& dir) {
  for (const char* model : {"distant_L15_dip0", "collinear_L15_dip0", "stacked_L15_dip0"}) {
    const nlohmann::json sweep = read_json(dir / "double-crack" / "models" / model / "stages" /
                                           "initial" / "window_sweep.json");
    const auto& smallest = sweep["points"][0];
    EXPECT_EQ(smallest["missed_fracture_ids"].size(), 0u) << model;
    EXPECT_NEAR(smallest["true_total_length_m"].get<double>(), 0.03, 1e-9) << model;
  }
}

void expect_rerun_reuses(const fs::path& dir) {
  const std::string before =
      read_file(dir / "single-crack" / "models" / "single_L15_dip0" / "summary.json");
  const auto again = run_demdfn("study paper --quick --out " + dir.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const nlohmann::json s = read_json(dir / "summary.json");
  for (const auto& [name, study] : s["studies"].items()) {
    EXPECT_EQ(study["computed"].get<int>(), 0) << name;
    EXPECT_EQ(study["reused"].get<int>(), study["models"].get<int>()) << name;
  }
  EXPECT_EQ(read_file(dir / "single-crack" / "models" / "single_L15_dip0" / "summary.json"),
            before);
}

TEST(StudyEndToEnd, QuickPaperStudy) {
  const fs::path dir = test_dir("study_quick");
  const auto first = run_demdfn("study paper --quick --out " + dir.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  expect_every_output(dir);
  expect_single_cracks_found(dir);
  expect_double_cracks_found(dir);
  expect_rerun_reuses(dir);
}

TEST(StudyEndToEndErrors, BadArgumentsExitWithAMessage) {
  const auto dir = test_dir("study_errors");
  const auto unknown = run_demdfn("study triple-crack --out " + dir.string());
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.output.find("unknown study 'triple-crack'"), std::string::npos)
      << unknown.output;
  const auto bad_set =
      run_demdfn("study single-crack --quick --set material.density=-1 --out " + dir.string());
  EXPECT_EQ(bad_set.exit_code, 1);
  EXPECT_NE(bad_set.output.find("material.density"), std::string::npos) << bad_set.output;
  const auto missing =
      run_demdfn("study case-2 --quick --traces /nonexistent/map.txt --out " + dir.string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("/nonexistent/map.txt"), std::string::npos) << missing.output;
  const auto rec = run_demdfn("recommend --particle-radius 0.5e-3 --crack-length -1");
  EXPECT_EQ(rec.exit_code, 1);
  EXPECT_NE(rec.output.find("--crack-length"), std::string::npos) << rec.output;
}

TEST(StudyEndToEndErrors, RecommendAnswersFromTheShippedTable) {
  const auto dir = test_dir("study_recommend");
  const auto r = run_demdfn("recommend --particle-radius 0.5e-3 --crack-length 0.03 --json " +
                            (dir / "r.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("recommended window: R_w/2R = "), std::string::npos) << r.output;
  const nlohmann::json j = read_json(dir / "r.json");
  EXPECT_NEAR(j["L_over_2R"].get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(j["window_radius_m"].get<double>(), j["window_ratio"].get<double>() * 1e-3, 1e-12);
  EXPECT_EQ(j["dips"].size(), 4u);
}

// The case studies on FracPaQ's real files (../shared/data/fracpaq).
TEST(StudyEndToEndRealData, CaseOneOnTheOrkneyPhotograph) {
  const std::string jpg = imaging_test::fracpaq_file("Orkney1a.jpg");
  if (jpg.empty())
    GTEST_SKIP()
        << "../shared/data/fracpaq/Orkney1a.jpg is not available (a clone without ../shared)";
  const auto dir = test_dir("study_case1_orkney");
  const auto r = run_demdfn("study case-1 --quick --image " + jpg + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(dir / "summary.json");
  EXPECT_GE(s["input"]["dfn"]["fractures"].get<int>(), 10);
  EXPECT_DOUBLE_EQ(s["matrix_value"].get<double>(), 6.0);
  EXPECT_GT(read_json(dir / "models" / "case1" / "summary.json")["removed_links"].get<int>(), 100);
  expect_figures_exist(dir / "REPORT.md");
}

TEST(StudyEndToEndRealData, CaseTwoOnTheSD11AMap) {
  const std::string map = imaging_test::fracpaq_file("SD11A.txt");
  if (map.empty())
    GTEST_SKIP() << "../shared/data/fracpaq/SD11A.txt is not available (a clone without ../shared)";
  const auto dir = test_dir("study_case2_sd11a");
  const auto r = run_demdfn("study case-2 --quick --traces " + map + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json s = read_json(dir / "summary.json");
  EXPECT_GE(s["input"]["dfn"]["fractures"].get<int>(), 10);
  EXPECT_GT(read_json(dir / "models" / "case2" / "summary.json")["removed_links"].get<int>(), 100);
  // A dense map on 1 mm disks: most disks touch a trace, so the dominant window value is
  // below the intact 6, but never above it.
  EXPECT_LE(s["matrix_value"].get<double>(), 6.0);
  EXPECT_EQ(s["ratios"].size(), 4u);
  expect_figures_exist(dir / "REPORT.md");
}

// A study stopped during its first model resumes from the checkpoint to the same result as an
// uninterrupted run.
TEST(StudyResume, InterruptedModelResumesBitForBit) {
  StudySettings s;
  s.quick = true;
  s.lengths = {0.015};
  s.dips = {0.0};
  const auto straight_dir = test_dir("study_resume_straight");
  StudyRunOptions quiet;
  quiet.progress = false;
  quiet.jobs = 1;
  ASSERT_FALSE(run_studies({StudyKind::single_crack}, s, straight_dir, quiet).stopped);

  const auto dir = test_dir("study_resume_stopped");
  StudyRunOptions stopping = quiet;
  int polls = 0;
  stopping.stop_requested = [&polls]() { return ++polls > 500; };
  const StudyRunResult stopped = run_studies({StudyKind::single_crack}, s, dir, stopping);
  ASSERT_TRUE(stopped.stopped);
  EXPECT_FALSE(fs::exists(dir / "REPORT.md"));
  const fs::path model = dir / "models" / "single_L15_dip0";
  EXPECT_TRUE(fs::exists(model / "checkpoint.bin"));
  ASSERT_FALSE(run_studies({StudyKind::single_crack}, s, dir, quiet).stopped);
  const nlohmann::json a = read_json(straight_dir / "models" / "single_L15_dip0" / "summary.json");
  const nlohmann::json b = read_json(model / "summary.json");
  EXPECT_EQ(a["state_hash"], b["state_hash"]);
  EXPECT_EQ(read_file(straight_dir / "optimal_windows.csv"),
            read_file(dir / "optimal_windows.csv"));
  EXPECT_TRUE(fs::exists(dir / "REPORT.md"));
}

}  // namespace
}  // namespace demdfn
