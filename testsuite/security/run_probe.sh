#!/bin/sh
# Runs one security probe in a fresh temporary directory and compares its output with the
# expected text. The directory holds:  inside.txt (a plain file), link_out -> /etc/passwd,
# sub/ (a folder). Usage: run_probe.sh SINEW PROBE.ps EXPECTED [sinew options...]
set -u
sinew=$1 probe=$2 expected=$3
shift 3
dir=$(mktemp -d "${TMPDIR:-/tmp}/sinew-security.XXXXXX") || exit 1
output=$(mktemp "${TMPDIR:-/tmp}/sinew-security-output.XXXXXX") || exit 1
trap 'rm -rf "$dir" "$output"' EXIT
printf 'hello\n' > "$dir/inside.txt"
ln -s /etc/passwd "$dir/link_out"
mkdir "$dir/sub"
cp "$probe" "$dir/probe.ps"
cd "$dir" || exit 1
"$sinew" -q "$@" probe.ps > "$output" 2>&1
if ! diff -u "$expected" "$output"; then
  echo "probe $probe: output differs from $expected" >&2
  exit 1
fi
# Under SAFER nothing may have been created, renamed or removed.
case " $* " in
  *" -dNOSAFER "*) ;;
  *) listing=$(ls -A | sort | tr '\n' ' ')
     if [ "$listing" != "inside.txt link_out probe.ps sub " ]; then
       echo "probe $probe changed the directory: $listing" >&2
       exit 1
     fi ;;
esac
exit 0
