#!/bin/sh
# vector_roundtrip.sh SINEW PSNR FORMAT FILE DPI MIN [SINEW-FLAGS...]
# Writes FILE as FORMAT (pdf, svg or eps), reads it back with a third-party renderer (pdftoppm,
# rsvg-convert, Ghostscript) and fails unless it matches sinew's own raster at DPI to MIN dB.
# The vector file is made at DPI too: programs that snap to device pixels (Illustrator's) draw
# differently at each resolution. An EPS file's box is the marks it paints, so Ghostscript reads
# it back onto a page of the raster's size (-g) rather than cropped to its box.
# Exits 77 (skipped) when that renderer is not installed.
sinew=$1 psnr=$2 format=$3 file=$4 dpi=$5 min=$6
shift 6  # what remains is passed to sinew (the samples need -dNOSAFER to run their library)
case $format in
  pdf) reader=pdftoppm ;;
  svg) reader=rsvg-convert ;;
  eps) reader=gs ;;
  *) echo "unknown format $format"; exit 1 ;;
esac
if ! command -v $reader >/dev/null 2>&1; then
  echo "$reader not found: skipped"
  exit 77
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-vector.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
# Letter is whole pixels at every resolution the tests use (A4 is not at 150 dpi): the raster
# drops the page's fraction of a pixel at the top, the vector page is its size in points, and
# the two would stand a fraction of a pixel apart.
"$sinew" -q -sPAPERSIZE=letter "$@" -r"$dpi" -o "$tmp/raster.png" "$file" </dev/null >/dev/null 2>&1
"$sinew" -q -sPAPERSIZE=letter "$@" -r"$dpi" -o "$tmp/out.$format" "$file" </dev/null >/dev/null 2>&1
if [ ! -s "$tmp/raster.png" ] || [ ! -s "$tmp/out.$format" ]; then
  echo "sinew wrote no output for $file"
  exit 1
fi
case $format in
  pdf) pdftoppm -r "$dpi" -png -singlefile "$tmp/out.pdf" "$tmp/read" ;;
  svg) rsvg-convert -d "$dpi" -p "$dpi" -b white -o "$tmp/read.png" "$tmp/out.svg" ;;
  eps) size=$(od -An -tu1 -j16 -N8 "$tmp/raster.png" |
              awk '{ printf "%dx%d", (($1*256+$2)*256+$3)*256+$4, (($5*256+$6)*256+$7)*256+$8 }')
       gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -r"$dpi" -g"$size" -dFIXEDMEDIA -dGraphicsAlphaBits=4 \
         -dTextAlphaBits=4 -sOutputFile="$tmp/read.png" "$tmp/out.eps" >/dev/null 2>&1 ;;
esac
if [ ! -s "$tmp/read.png" ]; then
  echo "$reader could not read sinew's $format output"
  exit 1
fi
value=$("$psnr" "$tmp/raster.png" "$tmp/read.png") || exit 1
echo "$(basename "$file") as $format at $dpi dpi: PSNR $value dB (needed $min)"
awk -v v="$value" -v m="$min" 'BEGIN { exit !(v >= m) }'
