#!/bin/sh
# The interactive executive: prompts, statements over several lines, errors reported and the
# session going on, quit. First through the --interactive mode (plain stdin, exact output),
# then on a real terminal (a pty from script(1), line editing on), checking the prompts. Where
# no pseudo-terminal can be made (no script(1), or a chroot without /dev/pts) the second part
# cannot run and the test reports a skip (status 77, ctest SKIP_RETURN_CODE).
# Usage: executive_test.sh SINEW DIR   (DIR holds executive.input and executive.expected)
set -u
sinew=$1 dir=$2
out=$(mktemp "${TMPDIR:-/tmp}/sinew-exec.XXXXXX") || exit 1
trap 'rm -f "$out"' EXIT
# The parts of error reports that say how the interpreter is built (execution and dictionary
# stacks) are not the executive's business and are left out of the comparison.
report_core() { grep -Ev '^(Execution stack:|   %interp_exit|Dictionary stack:|   --dict:|Current )' "$1"; }
"$sinew" -q --interactive < "$dir/executive.input" > "$out" 2>&1
report_core "$dir/executive.expected" | diff -u - "$(report_core "$out" > "$out.core"; echo "$out.core")" || exit 1
rm -f "$out.core"
if ! command -v script > /dev/null 2>&1; then
  echo "skipped the terminal session: no script(1)" >&2
  exit 77
fi
if ! script -qec true /dev/null > /dev/null 2>&1; then
  echo "skipped the terminal session: no pseudo-terminal can be made here" >&2
  exit 77
fi
# script runs sinew on a pty; sinew sees a terminal and uses libedit. Input is fed slowly
# enough that each line is read after its prompt.
(for line in '1 2 3' 'pop pop' '(a' 'b) =' 'quit'; do sleep 0.3; printf '%s\n' "$line"; done) |
  script -qec "$sinew -q" /dev/null > "$out" 2>&1
for want in '^PS>1 2 3' '^PS<3>pop pop' '^PS<1>(a' '^b) =' '^PS<1>quit'; do
  if ! tr -d '\r' < "$out" | grep -q "$want"; then
    echo "terminal session lacks $want:" >&2
    cat -v "$out" >&2
    exit 1
  fi
done
exit 0
