#!/bin/sh
# metrics.sh SINEW GS FILE: runs metrics.ps over FILE under Ghostscript and sinew and fails unless
# both print the same text metrics (a diff of the first differences otherwise). Exits 77 when
# Ghostscript is not installed or FILE was not made (FILE's .missing note says why).
here=$(cd "$(dirname "$0")" && pwd)
sinew=$1 gs=$2 file=$3
if [ -z "$gs" ] || ! command -v "$gs" >/dev/null 2>&1; then
  echo "Ghostscript not found: skipped"
  exit 77
fi
if [ ! -s "$file" ]; then
  echo "$(basename "$file") was not made: $(cat "${file%.ps}.missing" 2>/dev/null || echo "run generate.sh"): skipped"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-metrics.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
"$gs" -q -dNODISPLAY -dBATCH -dNOPAUSE -dNOSAFER -sFILE="$file" "$here/metrics.ps" </dev/null >"$tmp/expected" 2>/dev/null
"$sinew" -q -dNOSAFER -sFILE="$file" "$here/metrics.ps" </dev/null >"$tmp/actual" 2>/dev/null
fonts=$(grep -c ':$' "$tmp/expected") glyphs=$(grep -c '^  [0-9]' "$tmp/expected")
if ! cmp -s "$tmp/expected" "$tmp/actual"; then
  echo "$(basename "$file"): the text metrics differ (< gs, > sinew; code width llx lly urx ury, 1/100 pt at 100 pt):"
  diff "$tmp/expected" "$tmp/actual" | head -40
  echo "$(diff "$tmp/expected" "$tmp/actual" | grep -c '^<') of $glyphs lines of gs's differ"
  exit 1
fi
echo "$(basename "$file"): $fonts fonts, $glyphs glyphs: the same metrics as Ghostscript"
