// The routes of a study beyond one process give the single-process study's results, through
// the program as a user runs them (the quick paper study): job-array shards 1/3, 2/3, 3/3 and
// then --collect (which first names what is missing); the MPI runner under
// `mpirun --oversubscribe -n 3`; a rank killed in the middle, then the study finished
// without MPI; models of a run without MPI reused under MPI, a model that fails on a rank
// while the others finish, and a bad option that ends every rank with the message. Compared: each
// model's state hash, the tables, and the numbers of every summary.json (wall and CPU times aside;
// outcomes aside where the route reuses the models). The routes share one single-process run (CI
// time). The MPI tests skip when demdfn is built without MPI; the shards and the collect still run.
// (Release only: scripts/test.sh leaves StudyEndToEnd* out of the sanitizer pass.)
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli_support.hpp"
#include "json_support.hpp"

namespace demdfn {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::read_json;
using testing::run_demdfn;
using testing::test_dir;

const std::vector<std::string> kStudies{"single-crack", "double-crack", "case-1", "case-2"};

// A CSV without the named columns.
std::string without_columns(const std::string& csv, const std::vector<std::string>& drop) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  for (bool header = true; std::getline(in, line); header = false) {
    std::vector<std::string> fields;
    std::stringstream cells(line);
    for (std::string f; std::getline(cells, f, ',');) fields.push_back(f);
    if (header)
      for (const std::string& f : fields)
        keep.push_back(std::find(drop.begin(), drop.end(), f) == drop.end());
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (k >= keep.size() || keep[k]) out += fields[k] + ",";
    out += "\n";
  }
  return out;
}

// A summary without the keys (at any depth) that say how and how fast the models ran.
nlohmann::json without_keys(nlohmann::json j, const std::vector<std::string>& drop) {
  if (!j.is_object()) return j;
  for (const std::string& key : drop) j.erase(key);
  for (auto& [key, value] : j.items()) value = without_keys(value, drop);
  return j;
}

// `other` holds the results of `reference`: same state hashes, tables and summary numbers.
// `same_outcomes`: every model was computed in both (else the outcome counts are left out).
void expect_same_study(const fs::path& reference, const fs::path& other, bool same_outcomes) {
  // Times (wall and CPU) differ from run to run; every other column and key is compared.
  std::vector<std::string> columns{"wall_seconds", "measure_cpu_seconds", "map_cpu_seconds"},
      keys{"wall_seconds", "measure_cpu_seconds"};
  if (!same_outcomes) {
    columns.push_back("outcome");
    keys.insert(keys.end(), {"computed", "reused"});
  }
  std::size_t models = 0;
  for (const std::string& study : kStudies) {
    for (const auto& entry : fs::directory_iterator(reference / study / "models")) {
      const fs::path mine = other / study / "models" / entry.path().filename() / "summary.json";
      ASSERT_TRUE(fs::exists(mine)) << mine;
      EXPECT_EQ(read_json(mine)["state_hash"],
                read_json(entry.path() / "summary.json")["state_hash"])
          << mine;
      ++models;
    }
    for (const char* table : {"error_curves.csv", "optimal_windows.csv", "models.csv"}) {
      ASSERT_FALSE(read_file(reference / study / table).empty()) << study << "/" << table;
      EXPECT_EQ(without_columns(read_file(other / study / table), columns),
                without_columns(read_file(reference / study / table), columns))
          << study << "/" << table;
    }
    EXPECT_EQ(without_keys(read_json(other / study / "summary.json"), keys),
              without_keys(read_json(reference / study / "summary.json"), keys))
        << study;
  }
  EXPECT_EQ(models, 9u);
  EXPECT_EQ(read_file(other / "optimal_windows.csv"), read_file(reference / "optimal_windows.csv"));
  EXPECT_EQ(without_keys(read_json(other / "summary.json"), keys),
            without_keys(read_json(reference / "summary.json"), keys));
}

fs::path reference_study(const std::string& name) {
  const fs::path dir = test_dir(name);
  const auto r = run_demdfn("study paper --quick --quiet --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

std::size_t finished_models(const fs::path& dir) {
  std::size_t n = 0;
  for (const std::string& study : kStudies)
    if (fs::exists(dir / study / "models"))
      for (const auto& entry : fs::directory_iterator(dir / study / "models"))
        n += fs::exists(entry.path() / "summary.json");
  return n;
}

void expect_shards_then_collect_give(const fs::path& reference) {
  const fs::path dir = test_dir("routes_shards");
  const std::string study = "study paper --quick --quiet --out " + dir.string();
  std::size_t ran = 0;
  for (int k = 1; k <= 3; ++k) {
    if (k == 3) {
      // Two shards done: collect writes what it can and names the missing models.
      const auto early = run_demdfn(study + " --collect");
      EXPECT_EQ(early.exit_code, 1) << early.output;
      EXPECT_NE(
          early.output.find(fmt::format("--collect: {} of 9 models have no finished run", 9 - ran)),
          std::string::npos)
          << early.output;
      EXPECT_EQ(read_json(dir / "single-crack" / "summary.json")["missing"].get<std::size_t>() +
                    read_json(dir / "double-crack" / "summary.json")["missing"].get<std::size_t>() +
                    read_json(dir / "case-1" / "summary.json")["missing"].get<std::size_t>() +
                    read_json(dir / "case-2" / "summary.json")["missing"].get<std::size_t>(),
                9 - ran);
    }
    const auto r = run_demdfn(study + fmt::format(" --shard {}/3", k));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    if (k < 3) {
      EXPECT_FALSE(fs::exists(dir / "REPORT.md")) << "a shard writes no report";
    }
    // Each shard runs only its own models: the count grows by what the shard says it ran.
    const std::size_t now = finished_models(dir);
    EXPECT_NE(r.output.find(fmt::format("shard {}/3: {} of 9 models", k, now - ran)),
              std::string::npos)
        << r.output;
    EXPECT_GT(now, ran) << "shard " << k << " ran nothing";
    ran = now;
  }
  EXPECT_EQ(ran, 9u);
  const auto collect = run_demdfn(study + " --collect");
  ASSERT_EQ(collect.exit_code, 0) << collect.output;
  expect_same_study(reference, dir, false);
}

#ifdef DEMDFN_MPIEXEC
// The launcher as root in CI: OpenMPI refuses root unless told, for this command only; and
// without single-copy shared memory (process_vm_readv), which a container without ptrace
// rights refuses, for the models' messages of a few kB.
std::string mpirun(int ranks) {
  return fmt::format(
      "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
      "OMPI_MCA_btl_vader_single_copy_mechanism=none {} --oversubscribe -n {} {}",
      DEMDFN_MPIEXEC, ranks, DEMDFN_BINARY);
}

void expect_three_ranks_give(const fs::path& reference) {
  const fs::path dir = test_dir("routes_mpi");
  const auto r = testing::run_command(mpirun(3) + " study paper --quick --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 MPI ranks"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[9/9]"), std::string::npos) << r.output;
  expect_same_study(reference, dir, true);
}

// The pid of the rank `rank` that `launcher` started (its OMPI_COMM_WORLD_RANK), or -1.
pid_t rank_process(pid_t launcher, int rank) {
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string pid, comm, state;
    long parent = 0;
    if (!(stat >> pid >> comm >> state >> parent) || parent != launcher) continue;
    std::string environment = read_file(entry.path() / "environ");
    for (char& c : environment)
      if (c == '\0') c = '\n';
    if (environment.find(fmt::format("\nOMPI_COMM_WORLD_RANK={}\n", rank)) != std::string::npos)
      return static_cast<pid_t>(std::stol(name));
  }
  return -1;
}

void expect_killed_rank_then_rerun_gives(const fs::path& reference) {
  const fs::path dir = test_dir("routes_kill");
  const std::string command = "exec " + mpirun(3) + " study paper --quick --quiet --out " +
                              dir.string() + " > " + (dir / "mpirun.log").string() + " 2>&1";
  const pid_t launcher = fork();
  if (launcher == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(launcher, 0);
  // As soon as one model has finished, kill rank 1 (a worker, in the middle of its model).
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(3);
  pid_t victim = -1;
  while (std::chrono::steady_clock::now() < give_up) {
    if (finished_models(dir) > 0 && (victim = rank_process(launcher, 1)) > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(victim, 0) << read_file(dir / "mpirun.log");
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(launcher, &status, 0), launcher);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_file(dir / "mpirun.log");
  ASSERT_FALSE(fs::exists(dir / "REPORT.md")) << "the study ended before the kill";
  const std::size_t before = finished_models(dir);
  EXPECT_LT(before, 9u);

  const auto rerun = run_demdfn("study paper --quick --out " + dir.string());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  std::size_t reused = 0;
  const nlohmann::json summary = read_json(dir / "summary.json");
  for (const auto& [name, study] : summary["studies"].items())
    reused += study["reused"].get<std::size_t>();
  EXPECT_GE(reused, before) << rerun.output;
  expect_same_study(reference, dir, false);
}

// A model computed without MPI is reused by an MPI run of a larger study (the same model's
// config), in which one model fails on a rank while the others finish; the rerun under MPI
// runs that model only. A bad option ends every rank with the message.
TEST(StudyEndToEndMpi, LaptopModelsReusedFailedModelReportedAndBadOptionsEndEveryRank) {
  const fs::path dir = test_dir("routes_mpi_failure");
  // In a 30 mm sample: a third of the quick study's disks.
  const std::string study =
      " study single-crack --quick --lengths 0.015 --set sample.width=0.03 --set "
      "sample.height=0.03 --out " +
      dir.string();
  const auto laptop = run_demdfn(study + " --angles 0");
  ASSERT_EQ(laptop.exit_code, 0) << laptop.output;
  const fs::path blocked = dir / "models" / "single_L15_dip60";
  testing::write_file(blocked, "not a folder\n");
  const auto failed = testing::run_command(mpirun(2) + study + " --angles 0,30,60");
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("1 model(s) failed"), std::string::npos) << failed.output;
  EXPECT_NE(failed.output.find("1 of 3 models failed"), std::string::npos) << failed.output;
  const nlohmann::json first = read_json(dir / "summary.json");
  EXPECT_EQ(first["reused"].get<int>(), 1) << failed.output;
  EXPECT_EQ(first["computed"].get<int>(), 1) << failed.output;
  ASSERT_EQ(first["without_results"].size(), 1u);
  EXPECT_EQ(first["without_results"][0]["model"], "single_L15_dip60");
  fs::remove(blocked);
  const auto again = testing::run_command(mpirun(2) + study + " --angles 0,30,60");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const nlohmann::json second = read_json(dir / "summary.json");
  EXPECT_EQ(second["computed"].get<int>(), 1);
  EXPECT_EQ(second["reused"].get<int>(), 2);

  const auto bad = testing::run_command(mpirun(3) + study + " --set material.density=-1");
  EXPECT_NE(bad.exit_code, 0) << bad.output;
  EXPECT_NE(bad.output.find("material.density"), std::string::npos) << bad.output;
}
#endif

// One test, so that every route is compared with one single-process run (CI time).
TEST(StudyEndToEndRoutes, ShardsCollectAndMpiGiveTheSingleProcessResults) {
  const fs::path reference = reference_study("routes_reference");
  expect_shards_then_collect_give(reference);
#ifdef DEMDFN_MPIEXEC
  expect_three_ranks_give(reference);
  expect_killed_rank_then_rerun_gives(reference);
#endif
}

#ifndef DEMDFN_MPIEXEC
TEST(StudyEndToEndMpi, SkippedWithoutMpi) {
  GTEST_SKIP() << "demdfn is built without MPI (install libopenmpi-dev and configure with "
                  "-DDEMDFN_MPI=ON): the MPI routes are not tested (the shards and --collect are, "
                  "in StudyEndToEndRoutes)";
}
#endif

}  // namespace
}  // namespace demdfn
