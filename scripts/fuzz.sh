#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, address and undefined-behaviour sanitizers
# into build-fuzz/, and runs each for SECONDS (default 60) from its seed corpus in fuzz/corpus/.
# New inputs go to build-fuzz/corpus/<target>/ (the seeds are not touched); a crash leaves its
# input as build-fuzz/crash-* and ends the script with exit 1.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]
#
# targets: scene gltf image compare lesson overrides animate catalogue lights (all by default)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene gltf image compare lesson overrides animate catalogue lights)
build_dir=${BUILD_DIR:-build-fuzz}

scripts/install-deps.sh
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (apt-get install clang)" >&2; exit 1; }
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DPHONG_BUILD_TESTS=OFF -DPHONG_BUILD_VIEWER=OFF -DPHONG_BUILD_BENCHMARKS=OFF \
  -DPHONG_BUILD_FUZZERS=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}"
status=0
for target in "${targets[@]}"; do
  mkdir -p "$build_dir/corpus/$target"
  echo "fuzz: $target for ${seconds} s" >&2
  if ! "$build_dir/fuzz_$target" -max_total_time="$seconds" -rss_limit_mb=4096 \
      -artifact_prefix="$build_dir/crash-$target-" -print_final_stats=1 \
      "$build_dir/corpus/$target" "fuzz/corpus/$target" 2>"$build_dir/fuzz_$target.log"; then
    status=1
    echo "fuzz: $target FOUND A CRASH: see $build_dir/fuzz_$target.log and $build_dir/crash-$target-*" >&2
  fi
  grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" "$build_dir/fuzz_$target.log" |
    sed "s/^/fuzz: $target: /" >&2 || true
done
exit $status
