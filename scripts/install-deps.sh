#!/usr/bin/env bash
# Installs demdfn's build and test dependencies from Debian's packages.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build git clang-format clang libclang-rt-dev \
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libfmt-dev libomp-dev \
  libgtest-dev libgmock-dev libbenchmark-dev openmpi-bin libopenmpi-dev \
  libopencv-imgproc-dev libopencv-imgcodecs-dev libpng-dev \
  libgdal-dev gdal-bin \
  python3 python3-vtk9 python3-dev pybind11-dev python3-numpy python3-matplotlib \
  python3-pytest >/dev/null
