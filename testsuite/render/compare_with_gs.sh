#!/bin/sh
# compare_with_gs.sh SINEW PSNR GS FILE DPI MIN [GSFILE]
# Renders FILE with sinew and GSFILE (default FILE) with Ghostscript at DPI, page by page, and
# fails unless both write the same number of pages and the PSNR of every pair of pages is at
# least MIN dB (one line per page). Exits 77 (skipped) when Ghostscript is not installed.
sinew=$1 psnr=$2 gs=$3 file=$4 dpi=$5 min=$6 gsfile=${7:-$4}
if [ -z "$gs" ] || ! command -v "$gs" >/dev/null 2>&1; then
  echo "Ghostscript not found: skipped"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-render.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
"$gs" -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -r"$dpi" -dGraphicsAlphaBits=4 -dTextAlphaBits=4 \
  -sOutputFile="$tmp/gs-%d.png" "$gsfile" </dev/null >/dev/null 2>&1
if [ ! -s "$tmp/gs-1.png" ]; then
  echo "Ghostscript wrote no page for $gsfile"
  exit 1
fi
"$sinew" -q -r"$dpi" -o "$tmp/sinew-%d.png" "$file" </dev/null >/dev/null 2>"$tmp/err"
if [ ! -s "$tmp/sinew-1.png" ]; then
  echo "sinew wrote no page for $file:"
  cat "$tmp/err"
  exit 1
fi
name=$(basename "$file")
gs_pages=$(ls "$tmp"/gs-*.png | wc -l) sinew_pages=$(ls "$tmp"/sinew-*.png | wc -l)
status=0
if [ "$gs_pages" -ne "$sinew_pages" ]; then
  echo "$name: Ghostscript wrote $gs_pages pages, sinew $sinew_pages:"
  cat "$tmp/err"
  status=1
fi
page=1
while [ -s "$tmp/gs-$page.png" ] && [ -s "$tmp/sinew-$page.png" ]; do
  value=$("$psnr" "$tmp/gs-$page.png" "$tmp/sinew-$page.png") || exit 1
  label="$name at $dpi dpi"
  [ "$gs_pages" -gt 1 ] && label="$name page $page at $dpi dpi"
  echo "$label: PSNR $value dB (needed $min)"
  awk -v v="$value" -v m="$min" 'BEGIN { exit !(v >= m) }' || status=1
  page=$((page + 1))
done
exit $status
