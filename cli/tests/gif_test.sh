#!/bin/sh
# Animated GIF output: every page a frame of one file, at --fps, read back through OpenImageIO's
# oiiotool; the same bytes on every run and for any thread count; pages before an error kept;
# -dFirstPage/-dLastPage respected; a bad --fps or an unwritable name is exit status 2, no file.
# Usage: gif_test.sh SINEW
set -u
sinew=$1
if ! command -v oiiotool >/dev/null 2>&1; then
  echo "oiiotool not found: skipped"
  exit 77
fi
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-gif.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi; }
# info FILE: oiiotool's verbose description, one line
info() { oiiotool --info -v "$1" 2>&1 | tr '\n' ' '; }

# Four pages of 200 x 100 points, a square moving across a gradient of grey bars.
cat > "$dir/four.ps" <<'PS'
<< /PageSize [200 100] >> setpagedevice
0 1 3 {
  /i exch def
  0 1 9 { /b exch def b 10 div setgray b 20 mul 0 20 100 rectfill } for
  1 0 0 setrgbcolor i 40 mul 10 add 30 40 40 rectfill
  showpage
} for
PS
printf '%s\n' '<< /PageSize [200 100] >> setpagedevice' \
  '0 0 1 setrgbcolor 10 10 50 50 rectfill showpage' \
  '0 1 0 setrgbcolor 60 10 50 50 rectfill showpage' 'nosuchoperator' > "$dir/error.ps"

"$sinew" -q -r36 -o "$dir/four.gif" "$dir/four.ps" </dev/null >/dev/null 2>&1
status=$?
text=$(info "$dir/four.gif")
check "four pages: exit status 0 (was $status)" '[ $status -eq 0 ]'
check "four pages: 4 frames of 100 x 50" \
  'echo "$text" | grep -q "100 x  *50.*4 subimages"'
check "four pages: 12 fps is a delay of 8/100 s" 'echo "$text" | grep -q "FramesPerSecond: 100/8 "'
check "four pages: loops for ever" 'echo "$text" | grep -q "gif:LoopCount: 0"'

"$sinew" -q -r36 --fps 25 -o "$dir/fast.gif" "$dir/four.ps" </dev/null >/dev/null 2>&1
check "--fps 25 is a delay of 4/100 s" 'info "$dir/fast.gif" | grep -q "FramesPerSecond: 100/4 "'

for run in 1 2; do
  "$sinew" -q -r72 --threads $run -o "$dir/threads-$run.gif" "$dir/four.ps" </dev/null >/dev/null 2>&1
done
"$sinew" -q -r72 --threads 1 -o "$dir/again.gif" "$dir/four.ps" </dev/null >/dev/null 2>&1
check "same bytes on two runs" '[ -s "$dir/again.gif" ] && cmp -s "$dir/threads-1.gif" "$dir/again.gif"'
check "same bytes with --threads 1 and 2" \
  '[ -s "$dir/threads-1.gif" ] && cmp -s "$dir/threads-1.gif" "$dir/threads-2.gif"'

"$sinew" -q -r36 -dFirstPage=2 -dLastPage=3 -o "$dir/range.gif" "$dir/four.ps" </dev/null >/dev/null 2>&1
check "-dFirstPage=2 -dLastPage=3: 2 frames" 'info "$dir/range.gif" | grep -q "2 subimages"'

"$sinew" -q -r36 -o "$dir/error.gif" "$dir/error.ps" </dev/null >"$dir/error.log" 2>&1
status=$?
check "error after two pages: exit status 1 (was $status)" '[ $status -eq 1 ]'
check "error after two pages: both are frames" 'info "$dir/error.gif" | grep -q "2 subimages"'

"$sinew" -q -r36 -sDEVICE=gif -o "$dir/device.out" "$dir/four.ps" </dev/null >/dev/null 2>&1
check "-sDEVICE=gif writes a GIF whatever the name" \
  '[ "$(head -c 6 "$dir/device.out")" = "GIF89a" ]'

for fps in 0 51 1.5 x; do
  "$sinew" -q --fps $fps -o "$dir/bad-$fps.gif" "$dir/four.ps" </dev/null >/dev/null 2>"$dir/bad.err"
  status=$?
  check "--fps $fps: exit status 2 (was $status), a message, no file" \
    '[ $status -eq 2 ] && grep -q -- "--fps" "$dir/bad.err" && [ ! -e "$dir/bad-$fps.gif" ]'
done

"$sinew" -q -r36 -o "$dir/missing/dir/x.gif" "$dir/four.ps" </dev/null >/dev/null 2>&1
status=$?
check "unwritable name: exit status 2 (was $status), no file" \
  '[ $status -eq 2 ] && [ ! -e "$dir/missing" ]'

echo "1 2 add pop" > "$dir/nopage.ps"
"$sinew" -q -o "$dir/nopage.gif" "$dir/nopage.ps" </dev/null >/dev/null 2>&1
status=$?
check "no page: exit status 0 (was $status), no file" '[ $status -eq 0 ] && [ ! -e "$dir/nopage.gif" ]'

leftovers=$(find "$dir" -name '*.tmp')
check "no temporary file left" '[ -z "$leftovers" ]'
[ $failures -eq 0 ]
