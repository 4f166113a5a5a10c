#!/bin/sh
# OpenImageIO is loaded only when a TIFF, JPEG or EXR file is written: a run that writes none, or
# writes PNG (straight through libpng), must not map it (loading it costs 0.7 s of CPU and 120 MB);
# a TIFF write must work through the module next to the executable, and without the module that
# write fails with status 2 and says why, while PNG still works.
# Usage: image_module_test.sh SINEW
set -u
sinew=$1
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-module.XXXXXX") || exit 1
trap 'rm -rf "$dir"' EXIT
page='0 0 1 setrgbcolor 10 10 50 50 rectfill showpage'

if LD_DEBUG=libs "$sinew" -q /dev/null 2>&1 | grep -q 'OpenImageIO'; then
  echo "an empty run loaded OpenImageIO" >&2
  exit 1
fi

echo "$page" > "$dir/page.ps"
if LD_DEBUG=libs "$sinew" -q -r20 -o "$dir/page.png" "$dir/page.ps" 2>&1 | grep -q 'OpenImageIO'; then
  echo "a PNG write loaded OpenImageIO" >&2
  exit 1
fi
if [ "$(head -c 4 "$dir/page.png" | od -An -tx1 | tr -d ' ')" != "89504e47" ]; then
  echo "page.png is not a PNG file" >&2
  exit 1
fi
"$sinew" -q -r20 -o "$dir/page.tif" "$dir/page.ps" || { echo "TIFF write failed" >&2; exit 1; }
case "$(head -c 4 "$dir/page.tif" | od -An -tx1 | tr -d ' ')" in
  49492a00|4d4d002a) ;;
  *) echo "page.tif is not a TIFF file" >&2; exit 1 ;;
esac

# A copy of the executable alone finds no module, unless one is installed system-wide.
cp "$sinew" "$dir/sinew"
"$dir/sinew" -q -r20 -o "$dir/alone.png" "$dir/page.ps" || { echo "PNG without the module failed" >&2; exit 1; }
"$dir/sinew" -q -r20 -o "$dir/alone.tif" "$dir/page.ps" 2> "$dir/alone.err"
status=$?
if [ "$status" -ne 0 ]; then
  if [ "$status" -ne 2 ] || ! grep -q 'cannot load libsinew_imageio' "$dir/alone.err"; then
    echo "without its module: status $status, message:" >&2
    cat "$dir/alone.err" >&2
    exit 1
  fi
  [ ! -e "$dir/alone.tif" ] || { echo "a file was written without the module" >&2; exit 1; }
fi
exit 0
