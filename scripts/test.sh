#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with ctest.
#   scripts/test.sh              the suite in build/
#   scripts/test.sh --sanitize   the suite built with ASan+UBSan (and asserts) in build-sanitize/,
#                                less the browser test and with an eighth of the property ticks
# Real-robot tests read SPHEREGUARD_ROBOTS (default: ../shared/robots beside the checkout)
# and skip, with a message, where that folder does not exist.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"

build_dir=$root/build
cmake_args=()
ctest_args=()
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=$root/build-sanitize
  cmake_args=(-DSPHEREGUARD_SANITIZE=ON -DSPHEREGUARD_BUILD_BENCHMARKS=OFF)
  # Known leaks inside third-party libraries (see the file); ours are still reported.
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan_suppressions.txt:print_suppressions=0}
  # The viewer's browser test checks JavaScript in Chromium; the plain suite runs it.
  ctest_args=(-LE browser)
  shift
fi
if [ -z "${SPHEREGUARD_ROBOTS:-}" ] && [ -d "$root/../shared/robots" ]; then
  export SPHEREGUARD_ROBOTS=$(cd "$root/../shared/robots" && pwd)
fi
echo "test: SPHEREGUARD_ROBOTS=${SPHEREGUARD_ROBOTS:-<not set: real-robot tests will skip>}"

"$root/scripts/build.sh" "$build_dir" "${cmake_args[@]}"
cd "$build_dir"
ctest --output-on-failure -j "$(nproc)" "${ctest_args[@]}" "$@"
