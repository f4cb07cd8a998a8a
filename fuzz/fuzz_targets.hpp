// The fuzz targets: each feeds one input to one reader, which must either read it or throw
// demdfn::Error (a refusal with a message); any other exception, a crash or a sanitizer
// report is a bug. The same targets run under libFuzzer (fuzz/libfuzzer_main.cpp, a clang
// build: scripts/fuzz.sh) and in the test suite (tests/test_fuzz_targets.cpp: the seed corpora
// of fuzz/corpus/, every input a fuzzer ever found in fuzz/regressions/, and a time-bounded
// random mutation of the seeds).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace demdfn::fuzz {

using Target = void (*)(const std::uint8_t* data, std::size_t size);

struct NamedTarget {
  std::string name;  // the folder of its corpus: fuzz/corpus/<name>/
  Target run;
};

// config (TOML run configuration), fracpaq, csv, geojson, json, checkpoint (framing and
// model state), image (PNG, TIFF, JPEG), gis (a GeoPackage/Shapefile/any file through GDAL).
const std::vector<NamedTarget>& targets();

// Runs one target on one input: true when it was read or refused with demdfn::Error.
bool run_target(const NamedTarget& target, const std::vector<std::uint8_t>& input,
                std::string* failure);

}  // namespace demdfn::fuzz
