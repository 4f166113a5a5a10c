#!/bin/sh
# Runs every libFuzzer target (scanner, interpreter, program, filters, skeletal, shading, charstring, sfnt,
# cff, cmap) for SECONDS (default 60) each, one after the other, seeded from the test suite and
# the shared corpus (read in place; new inputs go to a scratch directory).
# Builds build-fuzz first if needed. Exits non-zero as soon as a target finds a crash.
set -eu
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${SINEW_FUZZ_BUILD:-$root/build-fuzz}
work=${SINEW_FUZZ_WORK:-$build/fuzz-work}
corpus_ps=${SINEW_CORPUS_PS:-$(cd "$(dirname "$0")/../.." && pwd)/shared/corpus/ps}
# The same allowed third-party leaks as the sanitizer test run (fontconfig's configuration).
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tools/lsan.supp:print_suppressions=0}

if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
        -DSINEW_FUZZ=ON -DSINEW_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
ninja -C "$build" -j"${SINEW_FUZZ_JOBS:-1}" sinew_scanner_fuzzer sinew_filters_fuzzer sinew_interpreter_fuzzer \
  sinew_program_fuzzer sinew_program_seeds sinew_skeletal_fuzzer sinew_shading_fuzzer sinew_fonts_charstring_fuzzer \
  sinew_fonts_sfnt_fuzzer sinew_fonts_cff_fuzzer sinew_fonts_cmap_fuzzer

ps_seeds="$root/testsuite/ops $root/testsuite/conformance $root/testsuite/security $root/testsuite/hostile"
[ -d "$corpus_ps" ] && ps_seeds="$ps_seeds $corpus_ps"

# run NAME BINARY SEEDS...: the fuzzer BINARY for $seconds s, its corpus in $work/NAME.
run() {
  name=$1; binary=$2; shift 2
  mkdir -p "$work/$name/corpus" "$work/$name/artifacts"
  # Earlier findings first (fuzz/regressions/NAME_*): each must now run without a report.
  for finding in "$root/fuzz/regressions/${name}"_*; do
    [ -f "$finding" ] || continue
    echo "== $name: replaying $(basename "$finding")"
    "$binary" "$finding" -timeout=20 -rss_limit_mb=2048 -close_fd_mask=1
  done
  echo "== $name: $seconds s"
  # -close_fd_mask=1: the programs' own output (error reports, print) is not wanted here.
  "$binary" "$work/$name/corpus" "$@" \
      -max_total_time="$seconds" -max_len=65536 -timeout=20 -rss_limit_mb=2048 \
      -close_fd_mask=1 -artifact_prefix="$work/$name/artifacts/" -print_final_stats=1
}

# The operator-program fuzzer's input is its own encoding: its seeds are the PostScript seeds
# translated (fuzz/program_seeds.cpp), made once.
program_seeds="$work/program/seeds"
if [ ! -d "$program_seeds" ]; then
  mkdir -p "$program_seeds"
  # shellcheck disable=SC2086
  find $ps_seeds -maxdepth 1 -type f \( -name '*.ps' -o -name '*.eps' \) \
    -exec "$build/fuzz/sinew_program_seeds" "$program_seeds" {} + >/dev/null
fi

# shellcheck disable=SC2086
run scanner "$build/fuzz/sinew_scanner_fuzzer" $ps_seeds "$root/fuzz/seeds/scanner"
# shellcheck disable=SC2086
run interpreter "$build/fuzz/sinew_interpreter_fuzzer" $ps_seeds
run program "$build/fuzz/sinew_program_fuzzer" "$program_seeds"
run filters "$build/fuzz/sinew_filters_fuzzer"
run skeletal "$build/fuzz/sinew_skeletal_fuzzer"
run shading "$build/fuzz/sinew_shading_fuzzer"
run charstring "$build/fonts/sinew_fonts_charstring_fuzzer"
# Font programs: seeded with the test fonts' sfnt and CFF and the findings kept beside them
# (fonts/fuzz/seeds/, replayed by fonts/tests/fuzz_regressions_test.cpp).
run sfnt "$build/fonts/sinew_fonts_sfnt_fuzzer" "$root/fonts/fuzz/seeds/sfnt"
run cff "$build/fonts/sinew_fonts_cff_fuzzer" "$root/fonts/fuzz/seeds/cff"
run cmap "$build/fonts/sinew_fonts_cmap_fuzzer"
