#!/bin/sh
# Fonts found the way Ghostscript finds them: a Fontmap in an -I folder (aliases and files), a
# font in a -sFONTPATH folder found by the /FontName inside it whatever the file is called, and
# the standard fonts through fontconfig. What sinew prints must be what gs prints (when gs is
# installed) and what the test expects.
# Usage: font_search_test.sh SINEW
set -u
sinew=$1
# The clear-text .t1 (the .pfb copy is binary: its segment lengths forbid editing the name).
urw=$(fc-list ':postscriptname=NimbusRoman-Regular:fontformat=Type 1' file | sed -n 's/: *$//p' | grep '[.]t1$' | sort | head -n 1)
[ -n "$urw" ] || { echo "skip: fonts-urw-base35 is not installed"; exit 77; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-fonts.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi; }

mkdir "$dir/lib" "$dir/fonts"
printf '/MyCourier /NimbusMonoPS-Regular ;\n/MyTimes (%s) ;\n/MyRoman /SinewTest ;\n' "$urw" > "$dir/lib/Fontmap"
# A URW font under another FontName and a file name that says nothing. (The name is one that
# would be substituted by Courier, so a substitution cannot pass for finding it.)
sed 's|/FontName /NimbusRoman-Regular def|/FontName /SinewTest def|' "$urw" > "$dir/fonts/x.t1"
cat > "$dir/fonts.ps" <<'PS'
/show-font {
  findfont dup /FontName get == 10 scalefont setfont
  (Hello) stringwidth exch == ==
  newpath 0 0 moveto (g) true charpath pathbbox 4 { 100 mul round 100 div == } repeat
} def
/MyCourier show-font /MyTimes show-font /SinewTest show-font /MyRoman show-font
/Times-Roman show-font
PS
run() { "$@" -I"$dir/lib" -sFONTPATH="$dir/nothing-here:$dir/fonts" "$dir/fonts.ps" 2>&1; }
out=$(run "$sinew" -q); status=$?
check "sinew ran" '[ $status -eq 0 ]'
check "Fontmap alias keeps the requested name" 'echo "$out" | sed -n 1p | grep -qx /MyCourier'
check "Courier is 30 wide for 5 letters at 10 pt" 'echo "$out" | sed -n 2p | grep -qx 30.0'
# metrics FONT: the six lines printed after /FONT
metrics() { echo "$out" | awk -v name="/$1" 'n > 0 { print; n-- } $0 == name { n = 6 }'; }
times=$(metrics Times-Roman)
for font in MyTimes SinewTest MyRoman; do
  metrics=$(metrics "$font")
  check "$font has Times-Roman's metrics" '[ -n "$metrics" ] && [ "$metrics" = "$times" ]'
done
check "no substitution" '! "$sinew" -I"$dir/lib" -sFONTPATH="$dir/fonts" "$dir/fonts.ps" 2>&1 | grep -q Substituting'
if command -v gs > /dev/null; then
  reference=$(run gs -q -dNODISPLAY -dBATCH -dNOPAUSE)
  check "gs prints the same" '[ "$out" = "$reference" ]'
fi
missing=$("$sinew" "$dir/fonts.ps" 2>&1 > /dev/null | head -n 1)
check "without the search path: gs's substitution message" \
  'echo "$missing" | grep -qx "Substituting font Courier for MyCourier."'
[ $failures -eq 0 ]
