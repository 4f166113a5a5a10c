#!/bin/sh
# Where output goes and what a failure leaves: a FIFO and a device node are written through,
# never replaced; a symlink stays and its target gets the file; a full disk (a small tmpfs, or
# /dev/full through a symlink) ends the job with one sinew: line and a non-zero status, the
# pages before it kept and no temporary left, in every format (JPEG's library would exit());
# kill -9 in the middle of a page leaves nothing; a page too large for GIF, or for the 2^28-pixel
# cap, is refused with the reason.
# Usage: output_targets_test.sh SINEW
set -u
sinew=$1
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-targets.XXXXXX") || exit 1
mounted=""
trap '[ -n "$mounted" ] && umount "$mounted"; rm -rf "$dir"' EXIT
failures=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAILED: $1"; failures=$((failures + 1)); fi; }
# leftovers DIR: the names in DIR that sinew may have left (hidden temporaries included)
leftovers() { find "$1" -name '.*sinew*' -o -name '*.tmp' | tr '\n' ' '; }

printf '0 0 1 setrgbcolor 10 10 100 100 rectfill showpage\n' > "$dir/one.ps"
printf '0 0 1 setrgbcolor 10 10 100 100 rectfill showpage\n1 0 0 setrgbcolor 10 10 100 100 rectfill showpage\n' > "$dir/two.ps"

# A FIFO: a reader gets the PNG, the FIFO stays a FIFO.
mkfifo "$dir/pipe"
cat "$dir/pipe" > "$dir/from-pipe" &
reader=$!
"$sinew" -q -r20 -sDEVICE=png16m -o "$dir/pipe" "$dir/one.ps"; status=$?
wait $reader
check "FIFO: exit status 0" '[ $status -eq 0 ]'
check "FIFO: the reader got a PNG" '[ "$(head -c 4 "$dir/from-pipe" | od -An -c | tr -d " ")" = "211PNG" ]'
check "FIFO: still a FIFO" '[ -p "$dir/pipe" ]'

# A private null device (mknod needs root), so that a regression cannot replace /dev/null.
if mknod "$dir/null" c 1 3 2>/dev/null; then
  for device in png16m jpeg tiff24nc gif pdfwrite; do
    "$sinew" -q -r20 -sDEVICE=$device -o "$dir/null" "$dir/one.ps"; status=$?
    check "device node ($device): exit status 0" '[ $status -eq 0 ]'
    check "device node ($device): still a character device" '[ -c "$dir/null" ]'
  done
else
  echo "skipped: mknod needs root"
fi
check "nothing left beside the FIFO and device" '[ -z "$(leftovers "$dir")" ]'

# A symlink: it stays, its target (through a relative chain) gets the new file.
echo old > "$dir/real.png"
ln -s real.png "$dir/link.png"
ln -s link.png "$dir/link2.png"
"$sinew" -q -r20 -o "$dir/link2.png" "$dir/one.ps"
check "symlink: the links stay" '[ -L "$dir/link.png" ] && [ -L "$dir/link2.png" ]'
check "symlink: the target holds the PNG" '[ "$(head -c 4 "$dir/real.png" | od -An -c | tr -d " ")" = "211PNG" ]'

# /dev/full through a symlink, page 2 of 2: page 1 kept, one sinew: line, status non-zero.
for ext in png jpg tif exr svg eps; do
  mkdir -p "$dir/full-$ext"
  ln -s /dev/full "$dir/full-$ext/p2.$ext"
  "$sinew" -q -r20 -o "$dir/full-$ext/p%d.$ext" "$dir/two.ps" 2> "$dir/err"; status=$?
  check "/dev/full ($ext): status non-zero" '[ $status -ne 0 ] && [ $status -lt 128 ]'
  check "/dev/full ($ext): one sinew: line naming the cause" \
    '[ "$(grep -c "^sinew: .*No space left on device" "$dir/err")" -eq 1 ]'
  check "/dev/full ($ext): page 1 kept" '[ -s "$dir/full-$ext/p1.$ext" ]'
  check "/dev/full ($ext): nothing left behind" '[ -z "$(leftovers "$dir/full-$ext")" ]'
done
# The formats that hold every page in one file.
for ext in gif pdf; do
  mkdir -p "$dir/full-$ext"
  ln -s /dev/full "$dir/full-$ext/a.$ext"
  "$sinew" -q -r20 -o "$dir/full-$ext/a.$ext" "$dir/two.ps" 2> "$dir/err"; status=$?
  check "/dev/full ($ext): status non-zero, one sinew: line" \
    '[ $status -ne 0 ] && [ $status -lt 128 ] && [ "$(grep -c "^sinew: .*No space left" "$dir/err")" -eq 1 ]'
  check "/dev/full ($ext): nothing left behind" '[ -z "$(leftovers "$dir/full-$ext")" ]'
done

# A full filesystem: a 256 KB tmpfs (mount needs root), and a page of coloured noise far too big
# for it after a small one.
mkdir "$dir/small"
if mount -t tmpfs -o size=256k tmpfs "$dir/small" 2>/dev/null; then
  mounted="$dir/small"
  printf '%s\n' '1 srand 1 1 20000 { pop rand 100 mod 100 div rand 100 mod 100 div' \
    'rand 100 mod 100 div setrgbcolor rand 612 mod rand 792 mod 4 4 rectfill } for showpage' \
    > "$dir/big.ps"
  for ext in jpg png tif; do
    "$sinew" -q -r150 -o "$dir/small/p%d.$ext" "$dir/one.ps" "$dir/big.ps" 2> "$dir/err"; status=$?
    check "full tmpfs ($ext): status non-zero, one sinew: line" \
      '[ $status -ne 0 ] && [ $status -lt 128 ] && [ "$(grep -c "^sinew: .*No space left" "$dir/err")" -eq 1 ]'
    check "full tmpfs ($ext): page 1 kept, page 2 absent" \
      '[ -s "$dir/small/p1.$ext" ] && [ ! -e "$dir/small/p2.$ext" ]'
    check "full tmpfs ($ext): nothing left behind" '[ -z "$(leftovers "$dir/small")" ]'
    rm -f "$dir/small"/*
  done
else
  echo "skipped: mounting a tmpfs needs root"
fi

# kill -9 while the page is being written: nothing at all is left.
mkdir "$dir/killed"
printf '1 1 4000 { 4000 div setgray 0 0 612 792 rectfill } for showpage\n' > "$dir/slow.ps"
"$sinew" -q -r300 --threads 1 -o "$dir/killed/out.png" "$dir/slow.ps" 2>/dev/null &
victim=$!
# Wait until it has the output open (an unnamed file shows as "(deleted)" in /proc).
opened=no
for _ in $(seq 1 300); do
  if ls -l /proc/$victim/fd 2>/dev/null | grep -q "$dir/killed"; then opened=yes; break; fi
  sleep 0.1
done
kill -9 $victim 2>/dev/null
wait $victim 2>/dev/null
check "kill -9 mid-page: the output was open when killed" '[ $opened = yes ]'
check "kill -9 mid-page: nothing left" '[ -z "$(ls -A "$dir/killed")" ]'

# GIF beyond what OpenImageIO's writer survives (it crashes past 16,909,320 pixels).
printf 'showpage\n' > "$dir/blank.ps"
"$sinew" -q -r450 -o "$dir/big.gif" "$dir/blank.ps" 2> "$dir/err"; status=$?
check "big GIF: refused, not a crash" '[ $status -ne 0 ] && [ $status -lt 128 ]'
check "big GIF: says why" 'grep -q "^sinew: .*16909320 pixels" "$dir/err"'
check "big GIF: no file" '[ ! -e "$dir/big.gif" ] && [ -z "$(leftovers "$dir")" ]'
"$sinew" -q -r400 -o "$dir/ok.gif" "$dir/blank.ps"; status=$?
check "GIF just under the limit: written" '[ $status -eq 0 ] && [ -s "$dir/ok.gif" ]'

# A page over the 2^28-pixel cap: the reason, not just "cannot render".
"$sinew" -q -r2000 -o "$dir/huge.png" "$dir/blank.ps" 2> "$dir/err"; status=$?
check "huge page: refused" '[ $status -ne 0 ] && [ ! -e "$dir/huge.png" ]'
check "huge page: says why" \
  'grep -q "^sinew: cannot render page 1: the page is [0-9]* x [0-9]* pixels, more than 268435456" "$dir/err"'

[ $failures -eq 0 ] && echo "all passed"
exit $((failures != 0))
