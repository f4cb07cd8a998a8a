#!/usr/bin/env bash
# Regenerates the synthetic example images and their ground truth in examples/images/
# (src/imaging/synthetic_image.cpp) from a release build.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release -G Ninja >/dev/null
cmake --build --preset release --target demdfn_tests
DEMDFN_WRITE_EXAMPLES="$PWD/examples/images" \
  build/release/tests/demdfn_tests --gtest_filter=ImagingExamples.ShippedImagesMatchTheGenerator
