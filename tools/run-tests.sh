#!/usr/bin/env bash
# Sets up, builds and runs every test: the normal build, and the library installed and used
# from a temporary prefix; the same suite under AddressSanitizer, UndefinedBehaviorSanitizer
# and LeakSanitizer; the band renderer's and the library's threads tests under
# ThreadSanitizer; then a short run of each libFuzzer target.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh --test
jobs=$(nproc)

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"
# The library installed in a temporary prefix, used by examples/consumer and from Python.
bash tools/check-install.sh build

cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSINEW_SANITIZE=ON >/dev/null
cmake --build build-asan -j "$jobs"
# Leaks are errors. tools/lsan.supp lists the only ones allowed: inside third-party libraries.
ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE slow

# ThreadSanitizer over what runs on several threads: the band renderer (raster's Render tests
# and the banded-against-unbanded renderings) and several library interpreters at once (the
# API's Threads tests). Only those targets are built, to keep CI short.
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSINEW_TSAN=ON >/dev/null
cmake --build build-tsan -j "$jobs" --target sinew_raster_tests sinew_render_bands sinew_api_tests
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
  ctest --test-dir build-tsan --output-on-failure -j "$jobs" -R '^Render\.|^render\.bands\.|^Threads\.'

# A short run of each fuzzer (scanner, whole interpreter, operator programs, skeletal engine,
# Type 1 charstrings, CMaps) on the seed corpora.
SINEW_FUZZ_JOBS="$jobs" bash fuzz/run-all.sh 20
