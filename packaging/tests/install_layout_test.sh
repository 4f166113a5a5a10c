#!/bin/sh
# cmake --install into a fresh prefix: the program, its resources (the harness and the stroke
# library, found from any folder, under SAFER too), the man page, completion and the docs are
# where GNUInstallDirs puts them, and the installed sinew runs a test file with no harness path.
# Usage: install_layout_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1 source=$2
prefix=$(mktemp -d "${TMPDIR:-/tmp}/sinew-install.XXXXXX")
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > "$prefix.log" 2>&1 || { cat "$prefix.log"; rm -f "$prefix.log"; exit 1; }
rm -f "$prefix.log"
fail() { echo "$*" >&2; exit 1; }
for f in bin/sinew share/sinew/harness.ps share/sinew/strokes/basic.ps share/man/man1/sinew.1 \
         share/bash-completion/completions/sinew share/zsh/site-functions/_sinew \
         share/doc/sinew/command-line.md share/doc/sinew/testing.md share/doc/sinew/README.md; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done
bash -n "$prefix/share/bash-completion/completions/sinew" || fail "the bash completion does not parse"
if command -v man > /dev/null 2>&1; then
  warnings=$(MANWIDTH=80 man --warnings -l "$prefix/share/man/man1/sinew.1" 2>&1 > /dev/null)
  [ -z "$warnings" ] || fail "man page warnings: $warnings"
  MANWIDTH=80 man -l "$prefix/share/man/man1/sinew.1" 2> /dev/null | grep -q 'sinew test' ||
    fail "the man page does not describe sinew test"
fi

work=$prefix/work
mkdir "$work"
cd "$work"
"$prefix/bin/sinew" --version > /dev/null || fail "the installed sinew does not run"
printf '(sum) { 1 2 add } 3 expect-equal\nharness-summary\n' > sum_test.ps
"$prefix/bin/sinew" test sum_test.ps | grep -q '^ok 1 - sum_test.ps:1: sum$' ||
  fail "the installed sinew test does not find its harness"
# The stroke library is sinew's own resource: run finds it under SAFER, from any folder; SAFER
# still keeps the rest of the file system out, through the resource folder too.
printf '(strokes/basic.ps) run (ran) =\n' > strokes.ps
[ "$("$prefix/bin/sinew" -q strokes.ps)" = ran ] || fail "(strokes/basic.ps) run fails under SAFER"
printf '{ (strokes/../../../../../../etc/passwd) (r) file } stopped { (refused) = } if\n' > escape.ps
[ "$("$prefix/bin/sinew" -q escape.ps)" = refused ] || fail "a resource name reaches outside under SAFER"
echo "installed into $prefix: program, resources, man page, completion, docs"
