// The study queue's progress (time left from the work done, durations) and its failures: a
// model that cannot run is reported in the progress, REPORT.md and summary.json while the
// others finish, and rerunning the study runs that model only.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "config/config_overlay.hpp"
#include "json_support.hpp"
#include "study/mpi_launch.hpp"
#include "study/queue_progress.hpp"
#include "study/study.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::read_json;
using testing::test_dir;

TEST(QueueProgress, DurationsAndTimeLeft) {
  EXPECT_EQ(duration_text(0.4), "0 s");
  EXPECT_EQ(duration_text(59.4), "59 s");
  EXPECT_EQ(duration_text(185.0), "3 min 05 s");
  EXPECT_EQ(duration_text(2 * 3600.0 + 7 * 60.0 + 10.0), "2 h 07 min");

  // 10 units of work on 2 workers. Unknown until a model has been computed; reused models
  // (no time spent) count as done but say nothing of the rate.
  QueueProgress p(5, 10.0, 2, false);
  EXPECT_LT(p.seconds_left(), 0.0);
  p.ended("a", 1.0, {ModelOutcome::reused, 0.01, {}});
  EXPECT_LT(p.seconds_left(), 0.0);
  // 2 units took 4 s: 2 s per unit; 7 units left over 2 workers: 7 s.
  p.ended("b", 2.0, {ModelOutcome::computed, 4.0, {}});
  EXPECT_DOUBLE_EQ(p.seconds_left(), 7.0);
  // A failed model is done too, and its (short) time says nothing of the rate: 5 left.
  p.ended("c", 2.0, {ModelOutcome::failed, 0.1, "no"});
  EXPECT_DOUBLE_EQ(p.seconds_left(), 5.0);
  // 4 units in 8 s more: still 2 s per unit, 1 unit left.
  p.ended("d", 4.0, {ModelOutcome::computed, 8.0, {}});
  EXPECT_DOUBLE_EQ(p.seconds_left(), 1.0);
  p.finish();
}

TEST(MpiLaunch, SeveralProcessesFromTheLauncherVariables) {
  EXPECT_TRUE((MpiLaunch{"OMPI_COMM_WORLD_SIZE", "3"}).several_processes());
  EXPECT_FALSE((MpiLaunch{"OMPI_COMM_WORLD_SIZE", "1"}).several_processes());
  EXPECT_FALSE((MpiLaunch{"PMI_SIZE", "1"}).several_processes());
  EXPECT_TRUE((MpiLaunch{"PMIX_RANK", "2"}).several_processes());
  EXPECT_FALSE((MpiLaunch{"PMIX_RANK", "0"}).several_processes());
}

// Two quick single-crack models; the folder of one is taken by a plain file, so it cannot
// run. The other finishes; the failure is in the result, the report and the summary; once
// the file is gone, a rerun computes that model and reuses the other.
TEST(StudyQueue, FailedModelIsReportedTheOthersFinishAndARerunRedoesIt) {
  StudySettings s;  // in a 30 mm sample: a third of the quick study's disks
  s.quick = true;
  s.lengths = {0.01};
  s.dips = {0.0, 30.0};
  for (const char* text : {"sample.width = 0.03", "sample.height = 0.03"})
    s.overrides.push_back(toml_assignment_layer(text));
  const fs::path dir = test_dir("study_queue_failure");
  const fs::path blocked = dir / "models" / "single_L10_dip30";
  fs::create_directories(blocked.parent_path());
  testing::write_file(blocked, "not a folder\n");
  StudyRunOptions quiet;
  quiet.progress = false;
  const StudyRunResult first = run_studies({StudyKind::single_crack}, s, dir, quiet);
  EXPECT_FALSE(first.stopped);
  EXPECT_EQ(first.models, 2u);
  EXPECT_EQ(first.failed, 1u);
  EXPECT_TRUE(fs::exists(dir / "models" / "single_L10_dip0" / "summary.json"));
  const nlohmann::json summary = read_json(dir / "summary.json");
  EXPECT_EQ(summary["failed"].get<int>(), 1);
  EXPECT_EQ(summary["computed"].get<int>(), 1);
  ASSERT_EQ(summary["without_results"].size(), 1u);
  EXPECT_EQ(summary["without_results"][0]["model"], "single_L10_dip30");
  EXPECT_EQ(summary["without_results"][0]["outcome"], "FAILED");
  const std::string report = read_file(dir / "REPORT.md");
  EXPECT_NE(report.find("## Models without results (1)"), std::string::npos) << report;
  EXPECT_NE(report.find("| [single_L10_dip30](models/single_L10_dip30/) | FAILED | "),
            std::string::npos)
      << report;

  fs::remove(blocked);
  const StudyRunResult again = run_studies({StudyKind::single_crack}, s, dir, quiet);
  EXPECT_EQ(again.failed, 0u);
  const nlohmann::json rerun = read_json(dir / "summary.json");
  EXPECT_EQ(rerun["computed"].get<int>(), 1);
  EXPECT_EQ(rerun["reused"].get<int>(), 1);
  EXPECT_TRUE(rerun["without_results"].empty());
  EXPECT_EQ(read_file(dir / "REPORT.md").find("Models without results"), std::string::npos);
}

// A study of 1,000 models collected before any has run: every model is named missing, in
// the result, the report's table and the summary, and nothing is run.
TEST(StudyQueue, CollectOfAThousandMissingModels) {
  StudySettings s;
  s.quick = true;
  for (int k = 1; k <= 10; ++k) s.lengths.push_back(0.002 * k);
  for (int k = 0; k < 100; ++k) s.dips.push_back(k);
  const fs::path dir = test_dir("study_queue_collect_1000");
  StudyRunOptions collect;
  collect.progress = false;
  collect.collect = true;
  const StudyRunResult r = run_studies({StudyKind::single_crack}, s, dir, collect);
  EXPECT_EQ(r.models, 1000u);
  ASSERT_EQ(r.missing.size(), 1000u);
  EXPECT_EQ(r.missing.front(), "single-crack/single_L2_dip0");
  EXPECT_EQ(r.missing.back(), "single-crack/single_L20_dip99");
  EXPECT_FALSE(fs::exists(dir / "models"));
  const nlohmann::json summary = read_json(dir / "summary.json");
  EXPECT_EQ(summary["missing"].get<int>(), 1000);
  EXPECT_EQ(summary["without_results"].size(), 1000u);
  EXPECT_NE(read_file(dir / "REPORT.md").find("## Models without results (1000)"),
            std::string::npos);
}

}  // namespace
}  // namespace demdfn
