#!/bin/sh
# EPS files as gs runs them: an EPS without showpage still gives its page (and one with
# showpage only its own), a plain PostScript file without showpage gives none, -dNOEPS turns
# the EPS rule off, leftovers on the stacks are cleared, and a DOS EPS (binary header, TIFF
# preview) runs its PostScript section. Page counts must be gs's (when gs is installed) and
# the DOS EPS must draw what the bare EPS draws.
# Usage: eps_test.sh SINEW PSNR
set -u
sinew=$1
psnr=$2
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-eps.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi; }

# eps NAME BODY: an EPS file of that body
eps() { printf '%s\n' '%!PS-Adobe-3.0 EPSF-3.0' '%%BoundingBox: 0 0 100 100' "$2" > "$dir/$1"; }
eps noshow.eps '0 0 1 setrgbcolor 10 10 50 50 rectfill'
eps show.eps '10 10 50 50 rectfill showpage'
eps after.eps '10 10 50 50 rectfill showpage 1 0 0 setrgbcolor 0 0 5 5 rectfill'
eps empty.eps ''
eps leftovers.eps '1 2 3 userdict begin /x 1 def'
printf '%s\n' '%!PS-Adobe-3.0' '10 10 50 50 rectfill' > "$dir/noshow.ps"

# pages PROGRAM OPTIONS... FILE: how many pages the program writes
pages() {
  program=$1; shift
  rm -f "$dir"/p-*.png
  case $program in
    gs) gs -q -dBATCH -dNOPAUSE -sDEVICE=png16m -r10 -sOutputFile="$dir/p-%d.png" "$@" > /dev/null 2>&1 ;;
    *) "$program" -q -r10 -o "$dir/p-%d.png" "$@" > /dev/null 2>&1 ;;
  esac
  ls "$dir"/p-*.png 2> /dev/null | wc -l
}
for case in "noshow.eps 1" "show.eps 1" "after.eps 1" "empty.eps 1" "noshow.ps 0" "leftovers.eps 1" \
            "-dNOEPS noshow.eps 0"; do
  set -- $case
  expected=$(eval echo \${$#})
  args=$(echo "$case" | sed 's/ [0-9]*$//' | sed "s|\([a-z]*\.e\?ps\)|$dir/\1|")
  got=$(pages "$sinew" $args)
  check "$args: $expected page(s)" '[ "$got" = "$expected" ]'
  if command -v gs > /dev/null; then
    reference=$(pages gs $args)
    check "$args: as many pages as gs" '[ "$got" = "$reference" ]'
  fi
done

out=$(printf '(%s) run count == currentdict userdict eq == /x where ==\n' "$dir/leftovers.eps" |
      "$sinew" -q -dNOSAFER -)
check "run of an EPS clears its operands, dictionaries and definitions" \
  '[ "$out" = "$(printf "0\ntrue\nfalse")" ]'

# A DOS EPS: 30-byte header (magic, PostScript offset and length, no WMF, TIFF offset and
# length, checksum 0xFFFF), then the PostScript section, then a (fake) TIFF preview.
/usr/bin/python3 - "$dir/noshow.eps" "$dir/dos.eps" <<'PY'
import struct, sys
ps = open(sys.argv[1], 'rb').read()
tiff = b'II*\x00' + b'\x00' * 60
header = struct.pack('<IIIIIIIH', 0xC6D3D0C5, 30, len(ps), 0, 0, 30 + len(ps), len(tiff), 0xFFFF)
open(sys.argv[2], 'wb').write(header + ps + tiff)
PY
"$sinew" -q -r72 -o "$dir/bare.png" "$dir/noshow.eps"
"$sinew" -q -r72 -o "$dir/dos.png" "$dir/dos.eps"; status=$?
check "DOS EPS: runs (exit 0)" '[ $status -eq 0 ]'
check "DOS EPS: draws what its PostScript section draws" \
  '[ -f "$dir/dos.png" ] && "$psnr" "$dir/bare.png" "$dir/dos.png" | grep -q "^inf"'
if command -v gs > /dev/null; then
  gs -q -dBATCH -dNOPAUSE -sDEVICE=png16m -r72 -sOutputFile="$dir/gs-dos.png" "$dir/dos.eps" > /dev/null 2>&1
  check "DOS EPS: the same pixels as gs" \
    '[ -f "$dir/gs-dos.png" ] && "$psnr" "$dir/gs-dos.png" "$dir/dos.png" | grep -q "^inf"'
fi
[ $failures -eq 0 ]
