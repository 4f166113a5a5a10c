#!/bin/sh
# Runs sinew on a PostScript file and compares its output with Ghostscript 10's, recorded in
# the .expected file beside it; a .input file beside it is its standard input.
# Usage: run_compare.sh SINEW FILE.ps
set -u
sinew=$1 ps=$2
expected=${ps%.ps}.expected
output=$(mktemp "${TMPDIR:-/tmp}/sinew-compare.XXXXXX") || exit 1
trap 'rm -f "$output"' EXIT
cd "$(dirname "$ps")" || exit 1
input=${ps%.ps}.input
[ -f "$input" ] || input=/dev/null
"$sinew" "$(basename "$ps")" < "$input" > "$output" 2>&1
diff -u "$expected" "$output"
