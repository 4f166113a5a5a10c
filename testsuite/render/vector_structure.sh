#!/bin/sh
# vector_structure.sh SINEW PSNR CHECK FILE [ARG] [SINEW-FLAGS...]
# Properties of sinew's vector output that hold whatever renders it (issue 16). CHECK is one of
#   resolution  the PDF made at -r72 and at -r300, read back by pdftoppm at 100 dpi, agree to
#               ARG dB (the drawing does not depend on -r);
#   gs          sinew's PDF and Ghostscript's pdfwrite PDF of FILE, both read back by pdftoppm at
#               100 dpi, agree to ARG dB;
#   bbox        the EPS file's %%BoundingBox is within 1 pt of the marks Ghostscript's bbox device
#               finds, cut to the page;
#   reproducible  with SOURCE_DATE_EPOCH set, two runs give the same bytes, with the date, the
#               producer and the title (ARG) in the document information.
# Every PDF written passes qpdf --check. Exits 77 (skipped) when a program needed is missing.
sinew=$1 psnr=$2 check=$3 file=$4 arg=$5
shift 5
for program in qpdf pdftoppm gs; do
  if ! command -v $program >/dev/null 2>&1; then
    echo "$program not found: skipped"
    exit 77
  fi
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-structure.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT

pdf() {  # pdf OUT [flags]: sinew's PDF of FILE, checked by qpdf
  out=$1
  shift
  "$sinew" -q "$@" -o "$out" "$file" </dev/null >/dev/null 2>&1
  if ! qpdf --check "$out" >"$tmp/qpdf.log" 2>&1; then
    cat "$tmp/qpdf.log"
    echo "qpdf --check fails on sinew's PDF of $file"
    exit 1
  fi
}
compare() {  # compare A.pdf B.pdf: PSNR of the two read back at 100 dpi against ARG
  pdftoppm -r 100 -png -singlefile "$1" "$tmp/a" && pdftoppm -r 100 -png -singlefile "$2" "$tmp/b" || exit 1
  value=$("$psnr" "$tmp/a.png" "$tmp/b.png") || exit 1
  echo "$(basename "$file") $check: PSNR $value dB (needed $arg)"
  awk -v v="$value" -v m="$arg" 'BEGIN { exit !(v >= m) }'
}

case $check in
  resolution)
    pdf "$tmp/72.pdf" "$@" -r72
    pdf "$tmp/300.pdf" "$@" -r300
    compare "$tmp/72.pdf" "$tmp/300.pdf" ;;
  gs)
    pdf "$tmp/sinew.pdf" "$@"
    gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=pdfwrite -sOutputFile="$tmp/gs.pdf" "$file" </dev/null >/dev/null 2>&1
    compare "$tmp/sinew.pdf" "$tmp/gs.pdf" ;;
  bbox)
    "$sinew" -q "$@" -o "$tmp/out.eps" "$file" </dev/null >/dev/null 2>&1
    ours=$(grep -a -m1 '^%%HiResBoundingBox:' "$tmp/out.eps" | cut -d: -f2)
    # Ghostscript's box is not cut to the page; A4 is sinew's default page, as gs's on Debian.
    theirs=$(gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=bbox "$file" 2>&1 </dev/null |
             grep -m1 '^%%HiResBoundingBox:' | cut -d: -f2)
    echo "$(basename "$file"): sinew$ours, Ghostscript$theirs (cut to 0 0 595 842)"
    echo "$ours $theirs" | awk '{
      split("0 0 595 842", page, " ")
      for (i = 1; i <= 4; i++) {
        g = $(i + 4)
        if (i <= 2 && g < page[i]) g = page[i]
        if (i > 2 && g > page[i]) g = page[i]
        d = $i - g
        if (d > 1 || d < -1) exit 1
      }
    }' ;;
  reproducible)
    SOURCE_DATE_EPOCH=1700000000 pdf "$tmp/a.pdf" "$@"
    SOURCE_DATE_EPOCH=1700000000 pdf "$tmp/b.pdf" "$@"
    cmp "$tmp/a.pdf" "$tmp/b.pdf" || exit 1
    qpdf --show-object=trailer "$tmp/a.pdf" | grep -q '/ID' || { echo "no /ID"; exit 1; }
    info=$(qpdf --qdf --object-streams=disable "$tmp/a.pdf" - | grep -a -B6 -A6 '/Producer')
    echo "$info"
    echo "$info" | grep -q '/CreationDate (D:20231114221320Z)' && echo "$info" | grep -q "/Title ($arg)" ;;
  *)
    echo "unknown check $check"
    exit 1 ;;
esac
