#!/bin/sh
# A program renders, under SAFER, a first page holding ink of the given colour (at least 500
# pixels of it at 72 dpi): the tutorial's steps (docs/tutorial.md) each draw something.
# Usage: renders_ink.sh SINEW COLOR_PIXELS PROGRAM R G B
set -u
sinew=$1 count=$2 program=$3
out=$(mktemp "${TMPDIR:-/tmp}/sinew-ink.XXXXXX") || exit 1
trap 'rm -f "$out" "$out.png"' EXIT
"$sinew" -q -dEPSCrop -dLastPage=1 -o "$out.png" "$program" || exit 1
pixels=$("$count" "$out.png" "$4" "$5" "$6") || exit 1
[ "$pixels" -ge 500 ] || { echo "$program: $pixels pixels of ink" >&2; exit 1; }
