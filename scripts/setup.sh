#!/usr/bin/env bash
# Everything a fresh Debian 12 machine needs before PBS runs: installs the Debian packages that
# are missing (see DEPENDENCIES in the README), configures a Release build and builds it on all
# cores. Re-running it is quick: nothing is installed twice and the build is incremental.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PBS_BUILD_DIR:-$root/build}

packages=(
  cmake g++ make pkg-config ccache clang clang-format libclang-rt-14-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev libboost-dev libboost-filesystem-dev nlohmann-json3-dev
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-declarative-dev qt6-speech-dev
  qt6-speech-flite-plugin libxkbcommon-dev fonts-dejavu-core xvfb xauth
  libsimbody-dev liblapack-dev libblas-dev python3
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler libpng-dev libjpeg-dev
  libpagmo-dev libopenmpi-dev openmpi-bin zlib1g-dev libnlopt-cxx-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Warnings are errors here (and so in CI, which runs this): a warning fails the build it is in.
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DPBS_WERROR=ON >/dev/null
elif ! grep -q '^PBS_WERROR:BOOL=ON$' "$build/CMakeCache.txt"; then
  cmake -S "$root" -B "$build" -DPBS_WERROR=ON >/dev/null
fi
cmake --build "$build" -j"$(nproc)"
