#!/bin/sh
# The Debian package in a clean Debian 12 (bookworm): cpack -G DEB, a minimal chroot made by
# debootstrap, apt installs the .deb with the dependencies dpkg-shlibdeps gave it, and the
# installed sinew renders a page to PNG (checked by file(1)) and runs a test file.
# Needs root, debootstrap and chroot; a mirror is needed the first time (the bare chroot is then
# cached as a tar file, SINEW_CHROOT_CACHE) and for apt's dependencies. Without them: skipped (77).
# Usage: deb_chroot_test.sh BUILD_DIR SOURCE_DIR
set -u
build=$1
mirror=${SINEW_DEBIAN_MIRROR:-http://deb.debian.org/debian}
cache=${SINEW_CHROOT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/sinew/bookworm-minbase.tar}
skip() { echo "skipped: $*" >&2; exit 77; }
fail() { echo "$*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || skip "needs root (debootstrap and chroot)"
command -v debootstrap > /dev/null 2>&1 || skip "needs debootstrap"
command -v cpack > /dev/null 2>&1 || skip "needs cpack"
reachable() { command -v curl > /dev/null 2>&1 && curl -fsI --max-time 10 "$mirror/dists/bookworm/Release" > /dev/null; }

work=$(mktemp -d "${TMPDIR:-/tmp}/sinew-deb.XXXXXX")
root=$work/root
trap 'umount "$root/proc" 2> /dev/null; rm -rf "$work"' EXIT
start=$(date +%s)
(cd "$build" && cpack -G DEB -B "$work/package" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack -G DEB failed"; }
deb=$(ls "$work"/package/sinew_*.deb 2> /dev/null | head -1)
[ -n "$deb" ] || fail "cpack made no .deb"
dpkg-deb -f "$deb" Depends | grep -q libpng || fail "the package does not depend on libpng: $(dpkg-deb -f "$deb" Depends)"

mkdir "$root"
if [ ! -f "$cache" ]; then
  reachable || skip "no cached chroot ($cache) and $mirror cannot be reached"
  debootstrap --variant=minbase bookworm "$root" "$mirror" > "$work/debootstrap.log" 2>&1 ||
    { tail -20 "$work/debootstrap.log"; fail "debootstrap failed"; }
  mkdir -p "$(dirname "$cache")"
  tar -C "$root" -cf "$cache.part" . && mv "$cache.part" "$cache"
else
  tar -C "$root" -xf "$cache" || fail "cannot unpack $cache"
fi
echo "chroot ready after $(( $(date +%s) - start )) s"
reachable || skip "$mirror cannot be reached for the package's dependencies"
cp /etc/resolv.conf "$root/etc/resolv.conf"
echo "deb $mirror bookworm main" > "$root/etc/apt/sources.list"
cp "$deb" "$root/tmp/sinew.deb"
mount -t proc proc "$root/proc" 2> /dev/null
in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root DEBIAN_FRONTEND=noninteractive "$@"; }
in_root apt-get update -q > "$work/apt.log" 2>&1 || { tail -5 "$work/apt.log"; skip "apt-get update failed in the chroot"; }
in_root apt-get install -y -q --no-install-recommends /tmp/sinew.deb file >> "$work/apt.log" 2>&1 ||
  { tail -20 "$work/apt.log"; fail "the .deb does not install in a clean Debian 12"; }

printf '%%!PS\n0 0 1 setrgbcolor 100 100 200 200 rectfill showpage\n' > "$root/tmp/page.ps"
in_root sh -c 'cd /tmp && sinew -q -o - page.ps | file -' > "$work/file.out" 2>&1
grep -q 'PNG image data' "$work/file.out" || { cat "$work/file.out"; fail "the installed sinew did not write a PNG"; }
printf '(sum) { 1 2 add } 3 expect-equal\n(strokes) { (strokes/basic.ps) run true } test\nharness-summary\n' > "$root/tmp/sum_test.ps"
in_root sh -c 'cd /tmp && sinew test sum_test.ps' > "$work/test.out" 2>&1 ||
  { cat "$work/test.out"; fail "sinew test fails in the chroot"; }
in_root man -w sinew > /dev/null 2>&1 || [ -f "$root/usr/share/man/man1/sinew.1.gz" ] || [ -f "$root/usr/share/man/man1/sinew.1" ] ||
  fail "no man page in the package"
echo "$(basename "$deb") installs and runs in a clean Debian 12 ($(( $(date +%s) - start )) s)"
