#!/usr/bin/env bash
# libFuzzer targets (fuzz/, clang, -fsanitize=fuzzer,address,undefined) built in build-fuzz/:
# each target first replays its corpus fuzz/corpus/<target>/, then fuzzes for
# ${DT3_FUZZ_SECONDS:-60} seconds starting from it. Any crash, sanitizer report, leak, timeout
# or abort by a target's own checks fails the script and names the input it saved.
# New inputs go to build-fuzz/corpus/<target>/, never into the repository; to grow the kept
# corpus, merge them by hand: fuzz_<target> -merge=1 fuzz/corpus/<target> build-fuzz/corpus/<target>
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${DT3_FUZZ_SECONDS:-60}"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DDT3_BUILD_FUZZ=ON -DDT3_BUILD_TESTS=OFF -DDT3_BUILD_CLI=OFF -DDT3_BUILD_BENCH=OFF \
  -DDT3_BUILD_PYTHON=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)"

export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# More OpenMP threads than cores (the triangulator target asks for up to 4) must not spin.
export OMP_WAIT_POLICY=passive

# Longest input per target: text and npy files of a few KB reach every branch of the readers;
# 2 + 3 * 200 bytes is the triangulator target's largest case (200 points).
declare -A max_len=([read_xyz]=4096 [read_npy]=2048 [read_node]=4096 [read_ele]=4096
                    [read_neigh]=4096 [triangulate]=602)
mkdir -p build-fuzz/artifacts build-fuzz/logs
status=0
for target in read_xyz read_npy read_node read_ele read_neigh triangulate; do
  bin="build-fuzz/fuzz/fuzz_$target"
  kept="fuzz/corpus/$target"
  work="build-fuzz/corpus/$target"
  log="build-fuzz/logs/$target.log"
  mkdir -p "$work"
  common=(-max_len="${max_len[$target]}" -timeout=10 -rss_limit_mb=2048
          -artifact_prefix="build-fuzz/artifacts/$target-")
  # Replay: every kept input once, nothing written (-runs=0 stops before mutating).
  if ! "$bin" "${common[@]}" -runs=0 "$kept" >"$log" 2>&1 ||
     ! "$bin" "${common[@]}" -max_total_time="$seconds" -print_final_stats=1 \
         "$work" "$kept" >>"$log" 2>&1; then
    echo "fuzz: $target FAILED (log $log):" >&2
    tail -n 40 "$log" >&2
    status=1
    continue
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  echo "fuzz: $target ok: $(find "$kept" -type f | wc -l) kept inputs replayed, ${runs:-0} runs in ${seconds}s"
done
exit "$status"
