#!/bin/sh
# compare_ink_with_gs.sh SINEW INK_DIFFERENCE GS FILE DPI MAX_FRACTION
# Renders FILE with sinew and with Ghostscript at DPI and fails unless both write the same pages
# and on every page the pixels that are ink in one rendering only are at most MAX_FRACTION of
# the ink (ink_difference.cpp). FILE paints with a skeletal stroke where defstroke exists and
# with plain stroke elsewhere. Exits 77 (skipped) when Ghostscript is not installed.
sinew=$1 inkdiff=$2 gs=$3 file=$4 dpi=$5 max=$6
if [ -z "$gs" ] || ! command -v "$gs" >/dev/null 2>&1; then
  echo "Ghostscript not found: skipped"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-ink.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
"$gs" -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -r"$dpi" -dGraphicsAlphaBits=4 \
  -sOutputFile="$tmp/gs-%d.png" "$file" </dev/null >/dev/null 2>&1
"$sinew" -q -r"$dpi" -o "$tmp/sinew-%d.png" "$file" </dev/null >/dev/null 2>"$tmp/err"
gs_pages=$(ls "$tmp" | grep -c '^gs-') sinew_pages=$(ls "$tmp" | grep -c '^sinew-')
if [ "$gs_pages" -eq 0 ] || [ "$gs_pages" -ne "$sinew_pages" ]; then
  echo "$(basename "$file"): Ghostscript wrote $gs_pages pages, sinew $sinew_pages:"
  cat "$tmp/err"
  exit 1
fi
status=0 page=1
while [ "$page" -le "$gs_pages" ]; do
  set -- $("$inkdiff" "$tmp/gs-$page.png" "$tmp/sinew-$page.png") || exit 1
  echo "$(basename "$file") page $page at $dpi dpi: $1 of $2 (gs) / $3 (sinew) ink pixels differ, $4 (at most $max)"
  awk -v v="$4" -v m="$max" 'BEGIN { exit !(v <= m) }' || status=1
  page=$((page + 1))
done
exit $status
