#!/usr/bin/env bash
# Installs what rlvsim needs on Debian 12 (as root, or with sudo), then
# configures and builds it in ./build. Safe to run again: apt-get skips what
# is installed and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake make g++ git pkg-config
  libsundials-dev libeigen3-dev libhdf5-dev nlohmann-json3-dev doctest-dev
  libcli11-dev libfmt-dev libnlopt-cxx-dev libxml2-dev
  libopenmpi-dev openmpi-bin  # rlvsim montecarlo under mpirun (app/campaign_mpi.h) and its test
  python3 python3-h5py python3-matplotlib python3-numpy
  clang libclang-rt-14-dev)  # the sanitizer and fuzzing builds of CI (scripts/run_sanitize.sh, run_fuzz.sh)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

BUILD_DIR=${RLVSIM_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
