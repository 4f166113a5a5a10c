#!/bin/sh
# Runs one hostile program under explicit small budgets and checks that it ended by itself as
# Ghostscript ends a failed job: the expected error reported on standard output
# ("Error: /limitcheck in ..."), exit status 1, and no crash or sanitizer report.
# The program's second line says what is expected: "% expect: /errorname" (or "any" for any
# PostScript error); an optional "% args: ..." line adds command-line options.
# Usage: run-hostile.sh SINEW FILE
set -u
sinew=$1 file=$2
expected=$(sed -n 's/^% expect: *//p' "$file" | head -n 1)
extra=$(sed -n 's/^% args: *//p' "$file" | head -n 1)
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT

# shellcheck disable=SC2086
"$sinew" -q -dBATCH -dNOPAUSE --max-ops 5000000 --timeout 10 --max-memory 256 \
    $extra "$file" >"$out" 2>"$err" </dev/null
status=$?

fail() { echo "$file: $1"; echo "--- stdout"; head -c 2000 "$out"; echo "--- stderr"; head -c 4000 "$err"; exit 1; }
[ "$status" -eq 1 ] || fail "exit status $status, expected 1"
if grep -aq -e 'AddressSanitizer' -e 'runtime error' -e 'LeakSanitizer' "$err"; then fail "sanitizer report"; fi
if [ "$expected" = any ]; then
  grep -aq '^Error: /[A-Za-z]* in ' "$out" || fail "no PostScript error reported"
else
  grep -aq "^Error: $expected in " "$out" || fail "expected Error: $expected"
fi
echo "$file: $(grep -a '^Error:' "$out" | head -n 1)"
