#!/bin/sh
# Installs the runtime package of a build tree into a temporary prefix, builds
# examples/runtime_loop against it with find_package(sphereguard), and runs it.
#   install_consumer_test.sh BUILD_DIR SOURCE_DIR GENERATOR CXX_COMPILER [CXX_FLAGS]
set -eu
build_dir=$1
source_dir=$2
generator=$3
compiler=$4
flags=${5:-}
work=$(mktemp -d "${TMPDIR:-/tmp}/sphereguard-install-test.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM

cmake --install "$build_dir" --prefix "$work/prefix" --component runtime
test -f "$work/prefix/include/sphereguard/runtime/controller.h"
test -f "$work/prefix/lib/cmake/sphereguard/sphereguardConfig.cmake" ||
  test -f "$work/prefix/lib64/cmake/sphereguard/sphereguardConfig.cmake"

# The installed headers are closed under #include: one file including every one of them
# compiles against the installed tree alone.
headers=$(cd "$work/prefix/include" && find sphereguard -name '*.h' | sort)
echo "installed headers: $(echo "$headers" | wc -l)"
for header in $headers; do printf '#include <%s>\n' "$header"; done > "$work/all_headers.cpp"
"$compiler" -std=c++20 -fsyntax-only $(pkg-config --cflags eigen3) -I"$work/prefix/include" \
  -I"$work/prefix/include/sphereguard" "$work/all_headers.cpp"

cmake -S "$source_dir/examples/runtime_loop" -B "$work/build" -G "$generator" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
cmake --build "$work/build" -j2
"$work/build/runtime_loop" --ticks 100 --no-sleep > "$work/run.log"
tail -n 3 "$work/run.log"
grep -q "100 ticks, 0 with a predicted collision" "$work/run.log"
if [ -n "${SPHEREGUARD_TEST_CONTROL_YAML:-}" ]; then
  "$work/build/runtime_loop" "$SPHEREGUARD_TEST_CONTROL_YAML" --ticks 50 --no-sleep | tail -n 1
fi
echo "install consumer test: ok"
