#!/bin/bash
# The Ghostscript command lines people type give what gs gives: the same arguments are run under
# gs and under sinew and the outcomes compared (standard output PNG read back, -c/-f, --,
# -dFirstPage naming, %% and %d in names, nullpage, bbox lines, error reports' file position,
# a device without output refused), and bad command lines and outputs give one line and a
# non-zero status. Skips (77) without gs.
# Usage: gs_command_line_test.sh SINEW
set -u
sinew=$1
command -v gs >/dev/null || { echo "no gs: skipped"; exit 77; }
python=/usr/bin/python3
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-gscli.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi; }
gsrun() { gs -q -dNOPAUSE -dBATCH "$@"; }
# png_size FILE: "WIDTHxHEIGHT MODE" of every PNG in FILE (concatenated ones too), read by python
png_info() {
  "$python" -c '
import sys, struct, zlib
data = open(sys.argv[1], "rb").read()
out = []
while data.startswith(b"\x89PNG\r\n\x1a\n"):
    i = 8
    while True:
        n, kind = struct.unpack(">I4s", data[i:i + 8])
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", data[i + 8:i + 18])
            out.append("%dx%d/%d/%d" % (w, h, depth, colour))
        i += 12 + n
        if kind == b"IEND":
            break
    data = data[i:]
print(" ".join(out) + (" trailing" if data else ""))' "$1"
}

printf '0 0 1 setrgbcolor 100 100 50.3 60.7 rectfill showpage\n1 setgray 10 10 20 20 rectfill 0 setgray 200 300 moveto 250 350 lineto stroke showpage\nshowpage\n' > three.ps
printf '%%!PS\n1 2 add\n(x) 3 add\n' > error.ps
printf '/p { (x) 3 add } def\n1 2\np 4 5 6\n' > error-in-proc.ps
printf '(x) 3 add' > error-at-end.ps
printf '1 2 } 3 4\n' > syntax-error.ps

# Standard output: a PNG per page, read back; the program's own output goes to stderr.
for out in "-o -" "-sOutputFile=-" "-sOutputFile=%stdout" "-o %stdout%"; do
  "$sinew" -q -r20 -sDEVICE=png16m $out three.ps > s.png 2>/dev/null
  gsrun -r20 -sDEVICE=png16m $out three.ps > g.png 2>/dev/null
  check "$out: the same PNGs on stdout as gs ($(png_info g.png))" '[ "$(png_info s.png)" = "$(png_info g.png)" ]'
done
"$sinew" -q -r20 -o - three.ps | file - > file.txt
check "-o - | file - says PNG" 'grep -q "PNG image data" file.txt'
"$sinew" -q -r20 -o - -c "(printed) print showpage" > s.png 2> s.err
check "-o -: print goes to stderr" '[ "$(cat s.err)" = printed ] && [ "$(png_info s.png)" = "165x234/8/2" ]'
check "no stray files named - or %stdout" '[ ! -e - ] && [ ! -e %stdout ] && [ ! -e %stdout% ]'
printf '(from stdin) = 1 2 add =\n' | "$sinew" -q - > s.txt
printf '(from stdin) = 1 2 add =\n' | gsrun -sDEVICE=nullpage - > g.txt
check "- reads the program from stdin" 'cmp -s s.txt g.txt'

# -c, -f, --
for args in '-c 1 2 add = -f three.ps' '-c (a) = (b) = -c (c) =' '-c /x 5 def -f -c x 2 mul ='; do
  "$sinew" -q -sDEVICE=nullpage $args > s.txt 2>&1
  gsrun -sDEVICE=nullpage $args > g.txt 2>&1
  check "$args: output as gs" 'cmp -s s.txt g.txt'
done
printf 'ARGUMENTS { = } forall\n' > args.ps
"$sinew" -q -sDEVICE=nullpage -- args.ps one -two --three > s.txt
gsrun -sDEVICE=nullpage -- args.ps one -two --three > g.txt
check "-- FILE ARGS: ARGUMENTS as gs" 'cmp -s s.txt g.txt'

# Page naming: -dFirstPage numbers files from 1, %% is %, %d in a PDF name is one file per page.
"$sinew" -q -r10 -dFirstPage=2 -o 's-%d.png' three.ps
gsrun -r10 -dFirstPage=2 -sDEVICE=png16m -o 'g-%d.png' three.ps
check "-dFirstPage=2: files from 1 as gs" '[ -e s-1.png ] && [ -e s-2.png ] && [ ! -e s-3.png ] && [ -e g-1.png ] && [ -e g-2.png ] && [ ! -e g-3.png ]'
"$sinew" -q -r10 -o 'p%%-%02d.png' three.ps
check "%% is % and %02d pads" '[ -e p%-01.png ] && [ -e p%-03.png ]'
"$sinew" -q -o 'doc-%d.pdf' three.ps
check "%d in a PDF name: one PDF per page" '[ -e doc-1.pdf ] && [ -e doc-3.pdf ] && head -c 5 doc-2.pdf | grep -q "%PDF-"'

# Devices
"$sinew" -sDEVICE=nullpage three.ps > s.txt 2>&1; status=$?
check "nullpage: status 0, nothing written" '[ $status -eq 0 ] && [ ! -s s.txt ]'
"$sinew" -q -sDEVICE=bbox three.ps > s.out 2> s.txt
gsrun -sDEVICE=bbox three.ps > g.out 2> g.txt
check "bbox: the lines gs prints on stderr" 'cmp -s s.txt g.txt && [ ! -s s.out ]'
"$sinew" -q -sDEVICE=bbox -r300 three.ps 2> s.txt
gsrun -sDEVICE=bbox -r300 three.ps 2> g.txt
check "bbox at -r300: as gs" 'cmp -s s.txt g.txt'
"$sinew" -q -sDEVICE=png16m three.ps 2> s.txt; status=$?
check "png16m without an output file is refused (gs refuses)" '[ $status -ne 0 ] && [ $(wc -l < s.txt) -eq 1 ]'
"$sinew" -q -r20 -sDEVICE=pngmono -o m.png three.ps
check "pngmono: 1-bit grey" '[ "$(png_info m.png)" = "165x234/1/0" ]'
"$sinew" -q -r30 -sDEVICE=jpeggray -o g.jpg three.ps
check "jpeggray: one component, 30 dpi in JFIF" 'file g.jpg | grep -q "components 1" && file g.jpg | grep -q "density 30x30" && file g.jpg | grep -q "resolution (DPI)"'
for paper in a3 a2 b5 letter archA; do
  s=$("$sinew" -q -sPAPERSIZE=$paper -c "currentpagedevice /PageSize get {cvi =only ( ) print} forall")
  g=$(gsrun -dNODISPLAY -sPAPERSIZE=$paper -c "currentpagedevice /PageSize get {cvi =only ( ) print} forall")
  check "-sPAPERSIZE=$paper: $g as gs" '[ "$s" = "$g" ]'
done
check "-h lists paper names" '"$sinew" -h | grep -q "Paper sizes:.*a3"'
s=$("$sinew" -q -dFIXEDMEDIA -c "<< /PageSize [100 100] >> setpagedevice currentpagedevice /PageSize get {cvi =only ( ) print} forall")
check "-dFIXEDMEDIA keeps the page size" '[ "$s" = "595 842 " ]'
s=$("$sinew" -q -dDEVICEWIDTHPOINTS=200 -dDEVICEHEIGHTPOINTS=300 -c "currentpagedevice /PageSize get {cvi =only ( ) print} forall")
check "-dDEVICEWIDTHPOINTS/HEIGHTPOINTS" '[ "$s" = "200 300 " ]'
"$sinew" -q -r144 -dDownScaleFactor=2 -o d.png three.ps
check "-dDownScaleFactor=2 at -r144: a 72 dpi page" 'png_info d.png | grep -q "^595x842/"'

# Error reports: the "Current file position is N" line as gs, byte for byte.
for f in error.ps error-in-proc.ps error-at-end.ps syntax-error.ps; do
  "$sinew" -q $f 2>/dev/null | tail -n 1 > s.txt
  gsrun -sDEVICE=nullpage $f 2>/dev/null | tail -n 1 > g.txt
  check "$f: the last line of the report as gs ($(cat g.txt))" 'cmp -s s.txt g.txt'
done

# -I and --permit-file-read= under SAFER
mkdir lib && printf '(from lib) =\n' > lib/piece.ps
check "-I: run finds a relative name there" '[ "$("$sinew" -q -Ilib -c "(piece.ps) run")" = "from lib" ]'
check "SAFER refuses it without -I" '! "$sinew" -q -c "(lib/piece.ps) run" >/dev/null 2>&1'
check "--permit-file-read=DIR/" '[ "$("$sinew" -q --permit-file-read=lib/ -c "(lib/piece.ps) run")" = "from lib" ]'
"$sinew" -q --permit-file-write=lib/ -c "(lib/out.txt) (w) file dup (hi) writestring closefile" 2>/dev/null
check "--permit-file-write=DIR/" '[ "$(cat lib/out.txt 2>/dev/null)" = hi ]'
check "SAFER still refuses other writes" '! "$sinew" -q --permit-file-write=lib/ -c "(out.txt) (w) file" >/dev/null 2>&1 && [ ! -e out.txt ]'

# Bad input: one line, non-zero status, nothing half-written.
"$sinew" -q --no-such-option three.ps 2> s.txt; status=$?
check "unknown option: one line, status 2" '[ $status -eq 2 ] && [ $(wc -l < s.txt) -eq 1 ]'
"$sinew" -q -dNOCACHE -sDEVICE=nullpage three.ps 2> s.txt; status=$?
check "an unimplemented gs switch is named in a warning" '[ $status -eq 0 ] && grep -q -- "-dNOCACHE" s.txt'
"$sinew" -q -o /nonexistent/x.png three.ps 2> s.txt; status=$?
check "missing output folder: one line, status 2" '[ $status -eq 2 ] && [ $(wc -l < s.txt) -eq 1 ]'
"$sinew" -q -r100 -o - three.ps 2> s.txt | head -c 10 > /dev/null; status=${PIPESTATUS[0]}
check "closed stdout: one line, status 2" '[ $status -eq 2 ] && [ $(wc -l < s.txt) -eq 1 ]'
"$sinew" -q -c "1 1 20000 { = } for" 2> s.txt | head -c 10 > /dev/null; status=${PIPESTATUS[0]}
check "closed stdout for the program's output: one line, status 2" '[ $status -eq 2 ] && [ $(wc -l < s.txt) -eq 1 ]'
"$sinew" -q -r20 -o - three.ps > /dev/full 2> s.txt; status=$?
check "stdout on /dev/full: one line, status 2" '[ $status -eq 2 ] && [ $(wc -l < s.txt) -eq 1 ]'
"$sinew" -q -r20 -sDEVICE=png16m -o /dev/full three.ps 2> s.txt; status=$?
check "-o /dev/full: one line, status 2" '[ $status -eq 2 ] && [ $(wc -l < s.txt) -eq 1 ]'

[ $failures -eq 0 ] && echo "all passed" || echo "$failures failed"
[ $failures -eq 0 ]
