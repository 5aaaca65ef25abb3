#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the whole default test suite in
# build-asan/ (-O1 -g -DNDEBUG: the code paths of Release, instrumented; a build without NDEBUG
# also checks the whole mesh after every phase, which costs about 80x at 50,000 points). Any
# report fails the test that triggered it: UB does not recover, ASan halts on the first error,
# leaks count.
# The heaviest triangulation tests divide their point or run counts by DT3_TEST_SCALE (here 4)
# so the instrumented run stays a few minutes on two cores; the Release suite keeps full sizes.
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-fno-sanitize-recover=all"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG" \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DDT3_SANITIZE=address,undefined -DDT3_BUILD_BENCH=OFF -DDT3_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan -j "$(nproc)"
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export DT3_TEST_SCALE="${DT3_TEST_SCALE:-4}"
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -LE slow --timeout 900
