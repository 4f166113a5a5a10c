#!/bin/sh
# compare.sh SINEW GS: runs every *.ps here under both and compares standard output, each cut
# before "Execution stack:" (the execution stack and what follows describe gs's own internals).
# Prints a diff for each program that differs; exits 1 if any does.
sinew=$1 gs=$2
status=0
tmp=${TMPDIR:-/tmp}/sinew-conformance.$$
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
for program in *.ps; do
  "$gs" -q -dNODISPLAY -dBATCH -dNOPAUSE -dNOSAFER "$program" 2>/dev/null | sed '/^Execution stack:/,$d' > "$tmp/expected"
  "$sinew" -q -dNOSAFER "$program" 2>/dev/null | sed '/^Execution stack:/,$d' > "$tmp/actual"
  if ! cmp -s "$tmp/expected" "$tmp/actual"; then
    echo "== $program differs (< gs, > sinew)"
    diff "$tmp/expected" "$tmp/actual" | head -40
    status=1
  fi
done
exit $status
