#!/usr/bin/env bash
# Inkscape's Pattern Along Path on the skeletal benchmark's work (see make_svg.py), headless:
# the effect is recomputed only after an action touches the object. Times the export with the
# effect and the same export of the bare cubic; the difference is the effect's cost.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
/usr/bin/python3 "$here/make_svg.py" > "$out/pap.svg"
/usr/bin/python3 "$here/make_svg.py" --plain > "$out/plain.svg"
actions="select-all:all;transform-translate:0,0;export-filename:$out/OUT.png;export-type:png;export-do"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
hyperfine -N --warmup 1 --runs "${1:-3}" --export-json "$out/t.json" \
  "inkscape $out/pap.svg --actions=${actions//OUT/pap}" \
  "inkscape $out/plain.svg --actions=${actions//OUT/plain}"
/usr/bin/python3 - "$out/t.json" <<'PY'
import json, sys
pap, plain = json.load(open(sys.argv[1]))["results"]
print(f"pattern along path: {pap['mean']:.3f} s, bare cubic: {plain['mean']:.3f} s, "
      f"effect alone ~ {pap['mean'] - plain['mean']:.3f} s wall, "
      f"{pap['user'] + pap['system'] - plain['user'] - plain['system']:.3f} s CPU")
PY
inkscape "$out/pap.svg" --actions="select-all:all;transform-translate:0,0;export-filename:$out/check.svg;export-plain-svg;export-type:svg;export-do" 2>/dev/null
echo "output path points in the exported SVG: $(grep -o '[-0-9.]*,[-0-9.]*' "$out/check.svg" | wc -l)"
