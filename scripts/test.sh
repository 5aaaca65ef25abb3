#!/usr/bin/env bash
# Sets up, builds and runs the default test suite (slow cases carry the CTest label "slow"):
# first the ThreadSanitizer build of the parallel tests (scripts/tsan.sh), then every default
# test of the Release build, then the whole default suite again under AddressSanitizer and
# UndefinedBehaviorSanitizer (scripts/asan.sh), then the libFuzzer targets, each replaying its
# corpus and fuzzing for DT3_FUZZ_SECONDS (default 60) seconds (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
scripts/tsan.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE slow --timeout 900
scripts/asan.sh
scripts/fuzz.sh
