// The memory estimate of a model (solver/model_estimate.hpp) against what a run really takes:
// `demdfn run` of bonded and unbonded models of several sizes, each in a child process whose
// peak resident memory (wait4's ru_maxrss) is read when it ends. The model's memory is that
// peak less the peak of a run of a tiny model (the program, its libraries and buffers). The
// estimate must bound it from above, and by no more than kSlack times: an estimate far above
// the truth would refuse models that fit.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "config/config_parser.hpp"
#include "solver/model_estimate.hpp"

extern char** environ;

namespace demdfn {
namespace {

namespace fs = std::filesystem;

// The largest estimate / measured ratio accepted: runs of 18,000 to 162,000 disks measured
// 1.16 to 1.46 (the smallest model the largest: the program's own memory varies by a few MiB).
constexpr double kSlack = 2.0;

// Peak resident bytes of `demdfn run CONFIG --out FOLDER`, which must succeed.
double peak_resident_bytes(const fs::path& config, const fs::path& folder) {
  const std::string program = DEMDFN_BINARY;
  const fs::path log = folder.string() + ".log";
  std::vector<std::string> args = {program,         "run",     config.string(), "--out",
                                   folder.string(), "--quiet", "--threads",     "2"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) {
    ADD_FAILURE() << "cannot start " << program;
    return 0.0;
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    ADD_FAILURE() << "demdfn run " << config << " failed:\n" << testing::read_file(log);
    return 0.0;
  }
  return 1024.0 * static_cast<double>(usage.ru_maxrss);  // Linux: kilobytes
}

std::string model_config(double side, double radius, bool bonded) {
  return "[sample]\nwidth = " + std::to_string(side) + "\nheight = " + std::to_string(side) +
         "\n[packing]\nradius = " + std::to_string(radius) +
         "\n[material.bond]\nenabled = " + (bonded ? "true" : "false") + "\n[solver]\nsteps = 20\n";
}

TEST(ModelMemory, EstimateBoundsTheResidentMemoryOfRuns) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine inflate resident memory";
#else
  const fs::path dir = testing::test_dir("model_memory");
  const fs::path tiny = testing::write_file(dir / "tiny.toml", model_config(0.005, 0.5e-3, true));
  const double base = peak_resident_bytes(tiny, dir / "tiny");
  ASSERT_GT(base, 0.0);
  struct Size {
    double side;
    bool bonded;
  };
  // About 18,000 and 72,000 disks of radius 0.25 mm, bonded or not.
  for (const Size s : {Size{0.0625, true}, Size{0.125, true}, Size{0.125, false}}) {
    const std::string name = "side" + std::to_string(s.side) + (s.bonded ? "_bonded" : "_free");
    const fs::path config =
        testing::write_file(dir / (name + ".toml"), model_config(s.side, 0.25e-3, s.bonded));
    const ModelEstimate e = estimate_model(load_config_file(config.string()));
    const double model = peak_resident_bytes(config, dir / name) - base;
    SCOPED_TRACE(name + ": " + e.describe());
    std::printf(
        "%s: %.0f particles, estimate %.1f MiB, measured %.1f MiB (peak %.1f MiB less "
        "%.1f MiB of a tiny run), ratio %.2f\n",
        name.c_str(), e.particles, e.bytes / 1048576.0, model / 1048576.0,
        (model + base) / 1048576.0, base / 1048576.0, e.bytes / model);
    EXPECT_GE(e.bytes, model);
    EXPECT_LE(e.bytes, kSlack * model);
  }
#endif
}

}  // namespace
}  // namespace demdfn
