// The command-line program: validate, run, bad input, and stop/resume through a real SIGINT.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_support.hpp"
#include "io/checkpoint.hpp"

namespace demdfn {
namespace {

using testing::read_file;
using testing::run_demdfn;
using testing::test_dir;
using testing::write_file;

const char* kSmallRun = R"([sample]
width = 0.01
height = 0.01
[packing]
type = "hexagonal"
radius = 0.5e-3
[[grip]]
name = "bottom"
y_min = 0.0
y_max = 0.0012
velocity = [0.0, -0.05]
[[grip]]
name = "top"
y_min = 0.0088
y_max = 0.01
velocity = [0.0, 0.05]
[solver]
steps = STEPS
[output]
vtk_interval = 500
)";

std::string small_run(int steps) {
  std::string s = kSmallRun;
  s.replace(s.find("STEPS"), 5, std::to_string(steps));
  return s;
}

TEST(Cli, ValidateAcceptsEveryExampleAndRejectsBadConfigWithFileLineAndRule) {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(DEMDFN_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".toml") continue;
    const auto r = run_demdfn("validate " + entry.path().string());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.output;
  }
  const auto dir = test_dir("cli_validate");
  const auto bad =
      write_file(dir / "bad.toml", "[sample]\nwidth = 0.1\n[packing]\nradius = -1.0\n");
  const auto r = run_demdfn("validate " + bad.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bad.toml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("packing.radius"), std::string::npos) << r.output;
  const auto missing = run_demdfn("run " + (dir / "nope.toml").string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("nope.toml: no such config file"), std::string::npos)
      << missing.output;
  const auto neither = run_demdfn("run");
  EXPECT_NE(neither.exit_code, 0);
  const auto bad_threads = run_demdfn("run " + bad.string() + " --threads -3");
  EXPECT_NE(bad_threads.exit_code, 0);
}

TEST(Cli, RunWritesTheDocumentedOutputs) {
  const auto dir = test_dir("cli_run");
  const auto cfg = write_file(dir / "run.toml", small_run(1000));
  const auto r = run_demdfn("run " + cfg.string() + " --out " + (dir / "out").string() + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"config.toml", "summary.json", "particles.csv", "bonds.csv", "cracks.csv",
                        "grips.csv", "particles.pvd", "bonds.pvd", "log.txt", "checkpoint.bin"})
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["steps"].get<int>(), 1000);
  EXPECT_GT(summary["particles"].get<int>(), 50);
  EXPECT_GT(summary["time_step_s"].get<double>(), 0.0);
  EXPECT_TRUE(summary["energy"].contains("kinetic_j"));
  // The resolved config is itself a valid config.
  EXPECT_EQ(run_demdfn("validate " + (dir / "out" / "config.toml").string()).exit_code, 0);
}

TEST(Cli, InterruptedAndResumedRunEqualsUninterruptedRun) {
  const auto dir = test_dir("cli_resume");
  const auto cfg = write_file(dir / "run.toml", small_run(60000));
  const auto whole =
      run_demdfn("run " + cfg.string() + " --out " + (dir / "whole").string() + " -q");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  // Start the same run, interrupt it with SIGINT part-way, then resume it.
  const std::string out = (dir / "parts").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(DEMDFN_BINARY, DEMDFN_BINARY, "run", cfg.c_str(), "--out", out.c_str(), "-q", "--threads",
          "2", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait until the run is under way (its first VTK frame exists), then interrupt.
  for (int k = 0;
       k < 200 && !std::filesystem::exists(dir / "parts" / "vtk" / "particles_000000500.vtu"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  ASSERT_TRUE(std::filesystem::exists(dir / "parts" / "checkpoint.bin"));
  ASSERT_FALSE(std::filesystem::exists(dir / "parts" / "summary.json"))
      << "the run finished before it could be interrupted: make it longer";
  const auto resumed = run_demdfn("run --resume " + out + " -q --threads 1");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const auto a = nlohmann::json::parse(read_file(dir / "whole" / "summary.json"));
  const auto b = nlohmann::json::parse(read_file(dir / "parts" / "summary.json"));
  EXPECT_EQ(a["state_hash"], b["state_hash"]);
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(read_file(dir / "whole" / "particles.csv"), read_file(dir / "parts" / "particles.csv"));
  EXPECT_EQ(read_file(dir / "whole" / "bonds.csv"), read_file(dir / "parts" / "bonds.csv"));
  EXPECT_EQ(read_file(dir / "whole" / "cracks.csv"), read_file(dir / "parts" / "cracks.csv"));
  EXPECT_EQ(read_file(dir / "whole" / "particles.pvd"), read_file(dir / "parts" / "particles.pvd"));
}

TEST(Cli, TruncatedOrCorruptCheckpointIsRefused) {
  const auto dir = test_dir("cli_corrupt");
  const auto cfg = write_file(dir / "run.toml", small_run(4000));
  ASSERT_EQ(run_demdfn("run " + cfg.string() + " --out " + (dir / "out").string() +
                       " -q --time-limit 0.000001")
                .exit_code,
            0);
  const auto ck = dir / "out" / "checkpoint.bin";
  ASSERT_TRUE(std::filesystem::exists(ck));
  std::string bytes = read_file(ck);
  {  // truncated
    std::ofstream(ck, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    const auto r = run_demdfn("run --resume " + (dir / "out").string() + " -q");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  }
  {  // one flipped byte in the payload
    std::string flipped = bytes;
    flipped[bytes.size() - 10] ^= 0x5a;
    std::ofstream(ck, std::ios::binary) << flipped;
    const auto r = run_demdfn("run --resume " + (dir / "out").string() + " -q");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("corrupt"), std::string::npos) << r.output;
  }
  {  // a checkpoint of another configuration
    std::ofstream(ck, std::ios::binary) << bytes;
    write_file(dir / "out" / "config.toml", read_file(dir / "out" / "config.toml") + "\n");
    std::string cfg_text = read_file(dir / "out" / "config.toml");
    cfg_text.replace(cfg_text.find("steps = 4000"), 12, "steps = 5000");
    write_file(dir / "out" / "config.toml", cfg_text);
    const auto r = run_demdfn("run --resume " + (dir / "out").string() + " -q");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("different configuration"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace demdfn
