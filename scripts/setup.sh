#!/usr/bin/env bash
# Installs every Debian package sphereguard needs to build, test and run, skipping the ones
# already present. Called by scripts/demo.sh and scripts/test.sh; safe to run again.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config ninja-build git ca-certificates
  # libraries the tool links
  libeigen3-dev liburdfdom-dev libtinyxml2-dev libconsole-bridge-dev libassimp-dev libnlopt-cxx-dev libcgal-dev libgmp-dev libmpfr-dev
  libboost-dev libyaml-cpp-dev libcli11-dev libfcl-dev nlohmann-json3-dev libtbb-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  # the report's 3D viewer inlines three.js from here
  libjs-three
  # tests and benchmarks only (KDL is the independent kinematics oracle, never a runtime need)
  libgtest-dev libgmock-dev libbenchmark-dev liborocos-kdl-dev libkdl-parser-dev liburdfdom-tools
  # the viewer's browser test (headless, software GL)
  chromium
  # the runtime API's reference (`docs` target) and its completeness test
  doxygen
  # fuzzing and sanitizers
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
