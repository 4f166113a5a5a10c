#!/usr/bin/env bash
# Rendering the shared corpus to PNG under sinew and Ghostscript at several resolutions:
# whole-process time (hyperfine), the sinew/gs ratio, and peak resident memory (/usr/bin/time).
# The memory runs come first and warm the caches, so hyperfine does no warm-up of its own.
# The corpus is read in place; bench/text_page.ps is added at the end. Failures are reported in the table, not hidden.
# Usage: bench/run-render.sh [path/to/sinew] [runs] [dpi...]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sinew=${1:-$here/../build/cli/sinew}
runs=${2:-2}
shift 2 2>/dev/null || shift $#
dpis=("$@"); [[ ${#dpis[@]} -gt 0 ]] || dpis=(300 600)
corpus=${CORPUS:-$(cd "$(dirname "$0")/../.." && pwd)/shared/corpus/ps}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

gs_render() { echo "gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -dGraphicsAlphaBits=4 -dTextAlphaBits=4 -r$1 -sOutputFile=$out/gs.png $2"; }
sinew_render() { echo "$sinew -q -r$1 -o $out/sinew.png $2"; }
peak_kb() { /usr/bin/time -f %M -o "$out/mem" $1 >/dev/null 2>"$out/err"; local rc=$?; echo "$(cat "$out/mem" | tail -1) $rc"; }

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-13s %4s %8s %8s %6s %8s %8s %6s %9s %9s  %s\n' \
  file dpi sinew_s gs_s ratio s_cpu g_cpu cpu_r s_MB gs_MB status
for file in "$corpus"/*.ps "$corpus"/*.eps "$here"/text_page.ps; do
  name=$(basename "$file")
  for dpi in "${dpis[@]}"; do
    read -r s_kb s_rc < <(peak_kb "$(sinew_render "$dpi" "$file")")
    s_err=$(head -c 120 "$out/err" | tr '\n' ' ')
    read -r g_kb g_rc < <(peak_kb "$(gs_render "$dpi" "$file")")
    status=ok
    [[ $s_rc == 0 ]] || status="SINEW FAILED rc=$s_rc: $s_err"
    [[ $g_rc == 0 ]] || status="$status; gs failed rc=$g_rc"
    if ! hyperfine -N -i --warmup 0 --runs "$runs" --export-json "$out/t.json" \
        "$(sinew_render "$dpi" "$file")" "$(gs_render "$dpi" "$file")" >/dev/null 2>&1; then
      printf '%-13s %4s %s\n' "$name" "$dpi" "hyperfine failed; $status"; continue
    fi
    /usr/bin/python3 - "$out/t.json" "$name" "$dpi" "$s_kb" "$g_kb" "$status" <<'PY'
import json, sys
s, g = json.load(open(sys.argv[1]))["results"]
cpu = lambda r: r["user"] + r["system"]
name, dpi, skb, gkb, status = sys.argv[2:]
print(f'{name:<13} {dpi:>4} {s["mean"]:8.3f} {g["mean"]:8.3f} {s["mean"]/g["mean"]:6.2f} '
      f'{cpu(s):8.3f} {cpu(g):8.3f} {cpu(s)/cpu(g):6.2f} {int(skb)/1024:9.1f} {int(gkb)/1024:9.1f}  {status}')
PY
  done
done
