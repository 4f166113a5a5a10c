#!/bin/sh
# Runs one hostile program under explicit small budgets and checks that it ended by itself as
# Ghostscript ends a failed job: the expected error reported on standard output
# ("Error: /limitcheck in ..."), exit status 1, and no crash or sanitizer report.
# The program's second line says what is expected: "% expect: /errorname" (several names: any
# of them, for a job that may meet one budget or another first - a sanitizer build is slower),
# "any" for any PostScript error, or "ok" for a job that ends normally (exit status 0). Optional
# lines: "% args: ..." adds command-line options (later ones override the defaults here);
# "% within: S" fails a run that took more than S seconds of wall time; "% peak-mb: N" fails
# a run whose peak resident memory passed N MB (measured by /usr/bin/time where there is one,
# and not under a sanitizer, whose shadow memory and quarantine inflate it).
# Usage: run-hostile.sh SINEW FILE
set -u
sinew=$1 file=$2
setting() { sed -n "s/^% $1: *//p" "$file" | head -n 1; }
expected=$(setting expect)
extra=$(setting args)
within=$(setting within)
peak_mb=$(setting peak-mb)
out=$(mktemp) err=$(mktemp) usage=$(mktemp)
trap 'rm -f "$out" "$err" "$usage"' EXIT

measure=""
if [ -n "$peak_mb" ] && [ -x /usr/bin/time ] && ! grep -aq __asan_init "$sinew"; then
  measure="/usr/bin/time -o $usage -f %M"
else
  peak_mb=""
fi
start=$(date +%s)
# shellcheck disable=SC2086
$measure "$sinew" -q -dBATCH -dNOPAUSE --max-ops 5000000 --timeout 10 --max-memory 256 \
    $extra "$file" >"$out" 2>"$err" </dev/null
status=$?
elapsed=$(( $(date +%s) - start ))

fail() { echo "$file: $1"; echo "--- stdout"; head -c 2000 "$out"; echo "--- stderr"; head -c 4000 "$err"; exit 1; }
if grep -aq -e 'AddressSanitizer' -e 'runtime error' -e 'LeakSanitizer' "$err"; then fail "sanitizer report"; fi
if [ "$expected" = ok ]; then
  [ "$status" -eq 0 ] || fail "exit status $status, expected 0"
  if grep -aq '^Error: /' "$out"; then fail "a PostScript error, expected none"; fi
else
  [ "$status" -eq 1 ] || fail "exit status $status, expected 1"
  if [ "$expected" = any ]; then
    grep -aq '^Error: /[A-Za-z]* in ' "$out" || fail "no PostScript error reported"
  else
    found=""
    for name in $expected; do
      if grep -aq "^Error: $name in " "$out"; then found=$name; fi
    done
    [ -n "$found" ] || fail "expected Error: $expected"
  fi
fi
if [ -n "$within" ] && [ "$elapsed" -gt "$within" ]; then fail "took $elapsed s, more than $within s"; fi
summary="$(grep -a '^Error:' "$out" | head -n 1)"
[ -n "$summary" ] || summary="ended normally"
if [ -n "$peak_mb" ]; then
  kb=$(tail -n 1 "$usage")
  [ "$kb" -le $((peak_mb * 1024)) ] || fail "peak memory $((kb / 1024)) MB, more than $peak_mb MB"
  summary="$summary (peak $((kb / 1024)) MB)"
fi
echo "$file: $summary in $elapsed s"
