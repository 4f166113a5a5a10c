#!/bin/sh
# text_as_text.sh SINEW PSNR FILE MIN-DB MIN-WORDS% [SINEW-FLAGS...]
# Writes FILE as PDF with sinew and with Ghostscript's pdfwrite and fails unless sinew's PDF
# passes qpdf --check, pdffonts lists every font embedded, subset and mapped to Unicode,
# pdftotext finds at least MIN-WORDS% of the words it finds in gs's PDF, and pdftoppm renders
# the two alike at 100 dpi to MIN-DB (issue 16: text stays text). Prints both file sizes.
# Exits 77 (skipped) without the tools.
sinew=$1 psnr=$2 file=$3 min=$4 minWords=$5
shift 5
for tool in gs qpdf pdffonts pdftotext pdftoppm; do
  if ! command -v $tool >/dev/null 2>&1; then echo "$tool not found: skipped"; exit 77; fi
done
if [ ! -f "$file" ]; then echo "$file not made (its producer is missing): skipped"; exit 77; fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-text.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
name=$(basename "$file")
"$sinew" -q "$@" -o "$tmp/sinew.pdf" "$file" </dev/null >/dev/null 2>"$tmp/stderr" || { cat "$tmp/stderr"; exit 1; }
gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=pdfwrite -sOutputFile="$tmp/gs.pdf" "$file" </dev/null >/dev/null 2>&1
qpdf --check "$tmp/sinew.pdf" >"$tmp/qpdf" 2>&1 || { echo "$name: qpdf --check fails"; cat "$tmp/qpdf"; exit 1; }
# pdffonts: columns from the right are object ID (2), uni, sub, emb.
fonts=$(pdffonts "$tmp/sinew.pdf" | tail -n +3)
bad=$(printf '%s\n' "$fonts" | awk 'NF > 0 && ($(NF-4) != "yes" || $(NF-3) != "yes" || $(NF-2) != "yes")')
if [ -z "$fonts" ] || [ -n "$bad" ]; then
  echo "$name: fonts not embedded, subset and mapped to Unicode:"; pdffonts "$tmp/sinew.pdf"; exit 1
fi
pdftotext "$tmp/sinew.pdf" "$tmp/sinew.txt"
pdftotext "$tmp/gs.pdf" "$tmp/gs.txt"
words=$(awk '
  FNR == 1 { part++ }
  { for (i = 1; i <= NF; i++) if (part == 1) ours[$i]++; else { total++; if (ours[$i] > 0) { ours[$i]--; found++ } } }
  END { printf "%d %d", found, total }' "$tmp/sinew.txt" "$tmp/gs.txt")
found=${words% *} total=${words#* }
pdftoppm -r 100 -png -singlefile "$tmp/sinew.pdf" "$tmp/sinew"
pdftoppm -r 100 -png -singlefile "$tmp/gs.pdf" "$tmp/gs"
value=$("$psnr" "$tmp/sinew.png" "$tmp/gs.png") || exit 1
echo "$name: $found of $total words of gs's PDF (needed $minWords%); first page PSNR $value dB (needed $min);" \
     "size $(wc -c <"$tmp/sinew.pdf") bytes, gs $(wc -c <"$tmp/gs.pdf")"
awk -v f="$found" -v t="$total" -v v="$value" -v m="$min" -v w="$minWords" \
  'BEGIN { exit !(t > 0 && f * 100 >= w * t && v >= m) }'
