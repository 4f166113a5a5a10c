#!/usr/bin/env bash
# The library as its users get it: installs a build (default build/) into a temporary prefix,
# builds examples/consumer against the installed CMake package and runs it (PNG, and TIFF
# through the installed image module), compiles it again through sinew.pc, and imports the
# installed Python package.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
prefix=$(mktemp -d /tmp/sinew-install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/include/sinew/sinew.h"
test -f "$prefix/lib/pkgconfig/sinew.pc"

cmake -S examples/consumer -B "$prefix/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$prefix/consumer" >/dev/null
out=$("$prefix/consumer/render_page" "0 0 1 setrgbcolor 0 0 72 72 rectfill (hi) print showpage" "$prefix/page-%d.tif")
echo "$out"
grep -q "^page 1: 413 x 585, 2500 inked pixels$" <<<"$out"
grep -q "^printed: hi$" <<<"$out"
test -s "$prefix/page-1.tif"

PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --exists sinew
# shellcheck disable=SC2046
g++ examples/consumer/render_page.cpp -o "$prefix/render_page_pc" $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs sinew) \
  -Wl,-rpath,"$prefix/lib"
"$prefix/render_page_pc" >/dev/null

site=$(ls -d "$prefix"/lib/python3*/dist-packages)
PYTHONPATH="$site" /usr/bin/python3 -c "
import sinew
assert sinew.run('(ok) print') == 'ok'
assert sinew.render(b'showpage', dpi=10)[0].shape == (117, 83, 4)
print('python: sinew', sinew.__version__, 'from', sinew.__file__)"
echo "install check passed"
