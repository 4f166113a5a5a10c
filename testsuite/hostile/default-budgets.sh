#!/bin/sh
# With no budget options at all, runaway programs still end: {save} loop and {gsave} loop on
# their nesting limits at once, {} loop on the default operation budget.
# Usage: default-budgets.sh SINEW DIR
set -u
sinew=$1 dir=$2
failures=0
for program in loop_save loop_gsave loop_empty; do
  "$sinew" -q -dBATCH -dNOPAUSE "$dir/$program.ps" >/tmp/sinew-default-$$.log 2>&1 </dev/null
  status=$?
  if [ $status -eq 1 ] && grep -q '^Error: /' /tmp/sinew-default-$$.log; then
    echo "ok: $program ended: $(grep '^Error:' /tmp/sinew-default-$$.log | head -n 1)"
  else
    echo "FAILED: $program (exit status $status)"; failures=$((failures + 1))
  fi
done
rm -f /tmp/sinew-default-$$.log
[ $failures -eq 0 ]
