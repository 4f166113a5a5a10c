#!/bin/sh
# -dEPSFitPage as gs_epsf.ps does it (the bounding box centred on the page, turned a quarter
# when the orientations differ, scaled to fit; %%HiResBoundingBox first; nothing without
# %%EndComments), compared with gs at >= 28 dB; and a PDF file named for what it is.
# Usage: eps_fit_test.sh SINEW PSNR
set -u
sinew=$1
psnr=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-epsfit.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi; }

printf '%s\n' '%!PS-Adobe-3.0 EPSF-3.0' '%%BoundingBox: 100 200 300 300' '%%EndComments' \
  '0 0 1 setrgbcolor 100 200 200 100 rectfill 1 0 0 setrgbcolor 100 200 40 30 rectfill showpage' > "$dir/landscape.eps"
printf '%s\n' '%!PS-Adobe-3.0 EPSF-3.0' '%%BoundingBox: 10 10 61 191' '%%HiResBoundingBox: 10.5 10.5 60.5 190.5' \
  '%%EndComments' '0 1 0 setrgbcolor 10.5 10.5 50 180 rectfill 0 setgray 10.5 10.5 20 20 rectfill' > "$dir/portrait.eps"
printf '%s\n' '%!PS-Adobe-3.0 EPSF-3.0' '%%BoundingBox: 10 10 60 200' \
  '0 1 0 setrgbcolor 10 10 50 190 rectfill' > "$dir/nocomments.eps"

render() {  # render OUTPUT OPTIONS... FILE
  out=$1; shift
  "$sinew" -q -r40 -o "$out" "$@" > /dev/null 2>&1
}
for file in landscape portrait nocomments; do
  for page in "" "-sPAPERSIZE=letter" "-g300x200"; do
    render "$dir/fit.png" -dEPSFitPage $page "$dir/$file.eps"
    render "$dir/plain.png" $page "$dir/$file.eps"
    if [ "$file" = nocomments ]; then
      check "$file $page: not fitted without %%EndComments" 'cmp -s "$dir/fit.png" "$dir/plain.png"'
    else
      check "$file $page: fitted" '! cmp -s "$dir/fit.png" "$dir/plain.png"'
    fi
    if command -v gs > /dev/null; then
      gs -q -dBATCH -dNOPAUSE -dSAFER -r40 -sDEVICE=png16m -dGraphicsAlphaBits=4 -dEPSFitPage $page -o "$dir/gs.png" "$dir/$file.eps" > /dev/null 2>&1
      db=$("$psnr" "$dir/fit.png" "$dir/gs.png" 2> /dev/null)
      check "$file $page: $db dB against gs (>= 28)" 'awk -v d="$db" "BEGIN { exit !(d + 0 >= 28) }"'
    fi
  done
done

# A PDF file: a message that names it, a non-zero status, never a PostScript error.
printf '%s\n' '%PDF-1.4' '1 0 obj << /Type /Catalog >> endobj' 'trailer << /Root 1 0 R >>' '%%EOF' > "$dir/doc.pdf"
"$sinew" -q -o "$dir/pdf.png" "$dir/doc.pdf" > "$dir/pdf.out" 2> "$dir/pdf.err"
status=$?
check "a PDF file: non-zero status" '[ "$status" -ne 0 ]'
check "a PDF file: says PDF files are not supported" 'grep -q "PDF files are not supported" "$dir/pdf.err"'
check "a PDF file: no PostScript error" '! grep -q "undefined" "$dir/pdf.err" "$dir/pdf.out"'
check "a PDF file: no page" '[ ! -e "$dir/pdf.png" ]'

[ "$failures" -eq 0 ]
