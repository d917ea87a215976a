#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build-fuzz/ and runs each for SECONDS.
#   scripts/fuzz.sh [SECONDS] [TARGET...]    default 60 s each; targets: control_yaml urdf mesh
# Each target starts from its seed corpus tests/fuzz_corpus/<target>/ (read only: new inputs
# go to a scratch folder, $SPHEREGUARD_FUZZ_WORK or build-fuzz/work/<target>/, never into the
# repository) and stops at the first crash, hang (-timeout=10 s per input) or leak, leaving
# the reproducer in <scratch>/artifacts/<target>/. SPHEREGUARD_FUZZ_SEED fixes libFuzzer's
# random seed (CI does, so that its short smoke run does the same work every time). Exits non-zero when any target found something.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(control_yaml urdf mesh)
build_dir=${SPHEREGUARD_FUZZ_BUILD:-$root/build-fuzz}
work=${SPHEREGUARD_FUZZ_WORK:-$build_dir/work}

"$root/scripts/setup.sh"
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DSPHEREGUARD_FUZZ=ON \
    -DSPHEREGUARD_BUILD_TESTS=OFF -DSPHEREGUARD_BUILD_BENCHMARKS=OFF
fi
cmake --build "$build_dir" -j "${SPHEREGUARD_JOBS:-$(nproc)}" --target "${targets[@]/#/fuzz_}"

# Known leaks inside third-party libraries (see the file); ours are still reported.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/scripts/lsan_suppressions.txt:print_suppressions=0}
seed_args=()
[ -n "${SPHEREGUARD_FUZZ_SEED:-}" ] && seed_args=(-seed="$SPHEREGUARD_FUZZ_SEED")
status=0
for target in "${targets[@]}"; do
  corpus=$work/$target
  artifacts=$work/artifacts/$target
  mkdir -p "$corpus" "$artifacts"
  echo "fuzz: $target for ${seconds}s (corpus $corpus, seeds tests/fuzz_corpus/$target)"
  # The first folder receives new inputs; the seed folder is only read.
  if ! "$build_dir/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
       -print_final_stats=1 -artifact_prefix="$artifacts/" "${seed_args[@]}" "$corpus" "$root/tests/fuzz_corpus/$target"; then
    echo "fuzz: $target FOUND A PROBLEM (reproducer in $artifacts)" >&2
    status=1
  fi
done
exit $status
