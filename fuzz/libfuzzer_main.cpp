// libFuzzer's entry point for the targets of fuzz_targets.hpp (a clang build with
// -fsanitize=fuzzer,address,undefined: scripts/fuzz.sh). The target is named by the
// environment variable DEMDFN_FUZZ_TARGET (config, fracpaq, csv, geojson, json, checkpoint,
// image, gis). An input a target fails on aborts, so libFuzzer keeps it as a crash file;
// copy it into fuzz/regressions/<target>/ so that the test suite replays it for ever.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_targets.hpp"

namespace {

const demdfn::fuzz::NamedTarget& chosen() {
  static const demdfn::fuzz::NamedTarget* target = [] {
    const char* name = std::getenv("DEMDFN_FUZZ_TARGET");
    for (const auto& t : demdfn::fuzz::targets())
      if (name != nullptr && t.name == name) return &t;
    std::fprintf(stderr, "DEMDFN_FUZZ_TARGET: expected one of");
    for (const auto& t : demdfn::fuzz::targets()) std::fprintf(stderr, " %s", t.name.c_str());
    std::fprintf(stderr, "\n");
    std::exit(2);
  }();
  return *target;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string failure;
  if (!demdfn::fuzz::run_target(chosen(), std::vector<std::uint8_t>(data, data + size),
                                &failure)) {
    std::fprintf(stderr, "%s\n", failure.c_str());
    std::abort();
  }
  return 0;
}
