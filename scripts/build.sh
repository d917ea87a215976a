#!/usr/bin/env bash
# Configures and builds sphereguard into build/ (optimized, with debug info).
# Usage: scripts/build.sh [BUILD_DIR] [extra cmake -D options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${1:-$root/build}
shift || true
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
else
  cmake -S "$root" -B "$build_dir" "$@" >/dev/null
fi
jobs=${SPHEREGUARD_JOBS:-$(nproc)}
cmake --build "$build_dir" -j "$jobs"
