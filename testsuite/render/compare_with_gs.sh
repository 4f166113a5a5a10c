#!/bin/sh
# compare_with_gs.sh SINEW PSNR GS FILE DPI MIN [GSFILE]
# Renders FILE with sinew and GSFILE (default FILE) with Ghostscript at DPI and fails unless the
# PSNR of the two PNGs is at least MIN dB. Exits 77 (skipped) when Ghostscript is not installed.
sinew=$1 psnr=$2 gs=$3 file=$4 dpi=$5 min=$6 gsfile=${7:-$4}
if [ -z "$gs" ] || ! command -v "$gs" >/dev/null 2>&1; then
  echo "Ghostscript not found: skipped"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-render.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
"$gs" -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -r"$dpi" -dGraphicsAlphaBits=4 -dTextAlphaBits=4 \
  -sOutputFile="$tmp/gs.png" "$gsfile" </dev/null >/dev/null 2>&1
if [ ! -s "$tmp/gs.png" ]; then
  echo "Ghostscript wrote no page for $gsfile"
  exit 1
fi
"$sinew" -q -r"$dpi" -o "$tmp/sinew.png" "$file" </dev/null >/dev/null 2>"$tmp/err"
if [ ! -s "$tmp/sinew.png" ]; then
  echo "sinew wrote no page for $file:"
  cat "$tmp/err"
  exit 1
fi
value=$("$psnr" "$tmp/gs.png" "$tmp/sinew.png") || exit 1
echo "$(basename "$file") at $dpi dpi: PSNR $value dB (needed $min)"
awk -v v="$value" -v m="$min" 'BEGIN { exit !(v >= m) }'
