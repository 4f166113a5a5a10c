#!/bin/sh
# Nothing lost, nothing partial, same bytes whatever the thread count.
# Usage: output-test.sh SINEW DIR (DIR holds the programs)
set -u
sinew=$1 dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi; }

for program in two_pages_then_error two_pages_then_loop; do
  mkdir "$tmp/$program"
  "$sinew" -q -dBATCH -dNOPAUSE -r36 --max-ops 2000000 -o "$tmp/$program/out-%d.png" \
      "$dir/$program.ps" >"$tmp/$program.log" 2>&1 </dev/null
  status=$?
  check "$program: exit status 1 (was $status)" '[ $status -eq 1 ]'
  check "$program: page 1 written" '[ -s "$tmp/$program/out-1.png" ]'
  check "$program: page 2 written" '[ -s "$tmp/$program/out-2.png" ]'
  check "$program: no third page" '[ ! -e "$tmp/$program/out-3.png" ]'
  check "$program: error reported" 'grep -q "^Error: /" "$tmp/$program.log"'
done

"$sinew" -q -dBATCH -dNOPAUSE -o "$tmp/missing/dir/out.png" "$dir/deterministic.ps" \
    >"$tmp/missing.log" 2>&1 </dev/null
status=$?
check "write to a missing directory: exit status 2 (was $status)" '[ $status -eq 2 ]'
check "write to a missing directory: no file" '[ ! -e "$tmp/missing" ]'

# A file that cannot be replaced: the directory exists, the page file is a directory.
mkdir -p "$tmp/blocked/out.png"
"$sinew" -q -dBATCH -dNOPAUSE -o "$tmp/blocked/out.png" "$dir/deterministic.ps" \
    >"$tmp/blocked.log" 2>&1 </dev/null
status=$?
check "write over a directory: exit status 2 (was $status)" '[ $status -eq 2 ]'
check "write over a directory: no partial file left" \
  '[ -z "$(find "$tmp/blocked" -type f)" ]'

for threads in 1 2; do
  "$sinew" -q -dBATCH -dNOPAUSE -r150 --threads $threads -o "$tmp/threads-$threads.png" \
      "$dir/deterministic.ps" >/dev/null 2>&1 </dev/null
done
check "same PNG bytes with --threads 1 and 2" \
  '[ -s "$tmp/threads-1.png" ] && cmp -s "$tmp/threads-1.png" "$tmp/threads-2.png"'

[ $failures -eq 0 ]
