// The fuzz targets (fuzz/fuzz_targets.hpp) in the test suite: every seed of fuzz/corpus/ and
// every input a fuzzer ever found (fuzz/regressions/) must be read or refused with
// demdfn::Error, and so must random mutations of the seeds for a bounded time per target
// (DEMDFN_FUZZ_SECONDS, default 2; a fixed seed, so a failure is reproduced by rerunning).
// This is a structured random-mutation driver, not coverage-guided fuzzing: libFuzzer runs
// the same targets in a clang build (scripts/fuzz.sh). Under the asan preset the sanitizers
// check every input too.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "fuzz_targets.hpp"

namespace demdfn {
namespace fuzz {
// gtest prints a parameter by its name.
void PrintTo(const NamedTarget& t, std::ostream* os) {
  *os << t.name;
}
}  // namespace fuzz
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

std::vector<std::pair<std::string, Bytes>> inputs_in(const fs::path& dir) {
  std::vector<std::pair<std::string, Bytes>> out;
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    out.emplace_back(e.path().filename().string(),
                     Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// One to eight edits: a byte replaced by a random or a "syntax" byte, inserted or erased, a
// run duplicated (long tokens, repeated tables), the input cut short, or a 4- or 8-byte
// field set to an extreme (sizes and counts of binary formats).
Bytes mutate(const Bytes& seed, Rng& rng) {
  static const char syntax[] = "0123456789.,-+eE \t\r\n#[]{}\":=x_aNnIi\\'\0\xff";
  Bytes m = seed;
  const int edits = 1 + static_cast<int>(rng.uniform() * 8);
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng.uniform() * n); };
  for (int e = 0; e < edits; ++e) {
    if (m.empty()) m.push_back(0);
    const std::size_t at = pick(m.size());
    switch (pick(7)) {
      case 0:
        m[at] = static_cast<std::uint8_t>(rng.next_u64());
        break;
      case 1:
        m[at] = static_cast<std::uint8_t>(syntax[pick(sizeof(syntax) - 1)]);
        break;
      case 2:
        m.insert(m.begin() + static_cast<std::ptrdiff_t>(at),
                 static_cast<std::uint8_t>(syntax[pick(sizeof(syntax) - 1)]));
        break;
      case 3:
        m.erase(m.begin() + static_cast<std::ptrdiff_t>(at),
                m.begin() + static_cast<std::ptrdiff_t>(std::min(m.size(), at + 1 + pick(16))));
        break;
      case 4: {
        const std::size_t len = std::min(m.size() - at, 1 + pick(32));
        const Bytes run(m.begin() + static_cast<std::ptrdiff_t>(at),
                        m.begin() + static_cast<std::ptrdiff_t>(at + len));
        m.insert(m.begin() + static_cast<std::ptrdiff_t>(at), run.begin(), run.end());
        break;
      }
      case 5:
        m.resize(at);
        break;
      default: {
        const std::size_t width = pick(2) == 0 ? 4 : 8;
        const std::uint8_t fill = pick(2) == 0 ? 0xff : 0x7f;
        for (std::size_t k = 0; k < width && at + k < m.size(); ++k) m[at + k] = fill;
        break;
      }
    }
  }
  return m;
}

double seconds_per_target() {
  const char* s = std::getenv("DEMDFN_FUZZ_SECONDS");
  return s != nullptr ? std::atof(s) : 2.0;
}

class FuzzTarget : public ::testing::TestWithParam<fuzz::NamedTarget> {};

TEST_P(FuzzTarget, SeedsRegressionsAndMutationsAreReadOrRefused) {
  const fuzz::NamedTarget& target = GetParam();
  const fs::path root = fs::path(DEMDFN_SOURCE_DIR) / "fuzz";
  const auto seeds = inputs_in(root / "corpus" / target.name);
  ASSERT_FALSE(seeds.empty()) << "no seed corpus in fuzz/corpus/" << target.name;
  std::string failure;
  for (const auto& set : {seeds, inputs_in(root / "regressions" / target.name)})
    for (const auto& [name, bytes] : set)
      EXPECT_TRUE(fuzz::run_target(target, bytes, &failure)) << name << ": " << failure;
  Rng rng(19);
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds_per_target());
  std::size_t runs = 0;
  while (std::chrono::steady_clock::now() < until) {
    const Bytes input = mutate(seeds[runs % seeds.size()].second, rng);
    ++runs;
    if (!fuzz::run_target(target, input, &failure)) {
      const fs::path kept = fs::path(DEMDFN_TEST_OUTPUT) / ("fuzz_failure_" + target.name);
      std::ofstream(kept, std::ios::binary)
          .write(reinterpret_cast<const char*>(input.data()),
                 static_cast<std::streamsize>(input.size()));
      FAIL() << target.name << ": mutation " << runs << " failed (" << failure
             << "); the input is in " << kept << ": add it to fuzz/regressions/" << target.name;
    }
  }
  RecordProperty("runs", static_cast<int>(runs));
  std::printf("%s: %zu mutated inputs\n", target.name.c_str(), runs);
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzTarget, ::testing::ValuesIn(fuzz::targets()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace demdfn
