#!/usr/bin/env bash
# Interpretation-bound programs under sinew and Ghostscript: checks that both print the same
# checksum, then times whole processes with hyperfine and prints a table with the sinew/gs ratio.
# Usage: bench/run-interp.sh [path/to/sinew] [runs]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sinew=${1:-$here/../build/cli/sinew}
runs=${2:-3}
gs_cmd="gs -q -dNODISPLAY -dBATCH -dNOPAUSE"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
# Wall time is what hyperfine reports; on a loaded machine user+sys CPU time is the steadier ratio.
printf '%-12s %9s %9s %7s %9s %9s %7s  %s\n' program sinew_s gs_s ratio sinew_cpu gs_cpu cpu_rat output
for ps in "$here"/ps/*.ps; do
  name=$(basename "$ps" .ps)
  s_out=$("$sinew" -q "$ps" 2>&1 || echo "sinew failed: $?")
  g_out=$($gs_cmd "$ps" 2>&1 || echo "gs failed: $?")
  if [[ "$s_out" == "$g_out" ]]; then check="same: ${s_out//$'\n'/ }"; else
    check="DIFFERENT: sinew '${s_out//$'\n'/ }' gs '${g_out//$'\n'/ }'"; fi
  hyperfine -N --warmup 1 --runs "$runs" --export-json "$out/$name.json" \
    "$sinew -q $ps" "$gs_cmd $ps" >/dev/null 2>&1 || { echo "$name: hyperfine failed"; continue; }
  /usr/bin/python3 - "$out/$name.json" "$name" "$check" <<'PY'
import json, sys
s, g = json.load(open(sys.argv[1]))["results"]
cpu = lambda r: r["user"] + r["system"]
print(f'{sys.argv[2]:<12} {s["mean"]:9.3f} {g["mean"]:9.3f} {s["mean"]/g["mean"]:7.2f} '
      f'{cpu(s):9.3f} {cpu(g):9.3f} {cpu(s)/cpu(g):7.2f}  {sys.argv[3]}')
PY
done
