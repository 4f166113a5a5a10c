#!/bin/sh
# cid_fonts_from_pdftops.sh SINEW PSNR GS MIN: CID-keyed fonts as a real producer writes them.
# Makes a PDF of Japanese text in Noto CJK (CFF CIDFonts) with cairo, converts it with
# `pdftops -level3` (CIDFontType 0 with Type 1 charstrings, StartData, Identity-H), and compares
# sinew's pages with Ghostscript's at 100 and 150 dpi (and at 100 dpi with the GlyphData made
# binary). Exits 77 (skipped) when cairo, pdftops or the fonts are missing.
sinew=$1 psnr=$2 gs=$3 min=$4
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3
command -v pdftops >/dev/null 2>&1 || { echo "pdftops not found: skipped"; exit 77; }
"$python" -c "import cairo" 2>/dev/null || { echo "python3-cairo not found: skipped"; exit 77; }
fc-list 2>/dev/null | grep -q "Noto Serif CJK JP" || { echo "Noto CJK fonts not found: skipped"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-cid.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
"$python" - "$tmp/cjk.pdf" <<'PYTHON' || exit 1
import sys, cairo
surface = cairo.PDFSurface(sys.argv[1], 400, 200)
c = cairo.Context(surface)
c.select_font_face("Noto Serif CJK JP")
c.set_font_size(24)
c.move_to(20, 60)
c.show_text("日本語のテキスト、漢字")
c.select_font_face("Noto Sans CJK JP")
c.set_font_size(14)
c.move_to(20, 120)
c.show_text("縦書きではない横書きの文章です。")
surface.show_page()
PYTHON
pdftops -level3 "$tmp/cjk.pdf" "$tmp/cjk.ps" || exit 1
grep -q StartData "$tmp/cjk.ps" || { echo "pdftops wrote no CIDFont"; exit 1; }
# The same CIDFonts with binary StartData, as CIDFont resource files have them.
"$python" - "$tmp/cjk.ps" "$tmp/cjk-binary.ps" <<'PYTHON' || exit 1
import re, sys
text = open(sys.argv[1], "rb").read()
def binary(m):
    data = bytes.fromhex(re.sub(rb"\s", b"", m.group(2)).decode())
    return b"(Binary) %d StartData " % len(data) + data
open(sys.argv[2], "wb").write(re.sub(rb"\(Hex\) (\d+) StartData\s*([0-9a-fA-F\s]*)>", binary, text))
PYTHON
grep -q "(Binary)" "$tmp/cjk-binary.ps" || { echo "no binary StartData made"; exit 1; }
status=0
for dpi in 100 150; do
  "$here/compare_with_gs.sh" "$sinew" "$psnr" "$gs" "$tmp/cjk.ps" "$dpi" "$min" || status=1
done
"$here/compare_with_gs.sh" "$sinew" "$psnr" "$gs" "$tmp/cjk-binary.ps" 100 "$min" || status=1
exit $status
