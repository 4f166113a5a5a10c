#!/usr/bin/env bash
# Text-heavy documents, sinew against Ghostscript: a 51-page groff manual (groff(7),
# groff_diff(7) and groff_hdtbl(7) through `groff -man -Tps`) and a 20-page LaTeX article
# (text/article.tex through latex and dvips), every page to PNG at 150 and 300 dpi.
# Prints wall and CPU time (hyperfine), peak resident memory (/usr/bin/time), and the
# sinew/gs ratios. The documents are generated each run from what is installed (groff,
# texlive-latex-base); a missing producer is said, not skipped silently.
# Usage: bench/text/run-text.sh [path/to/sinew] [runs] [dpi...]
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sinew=${1:-$here/../../build/cli/sinew}
runs=${2:-2}
shift 2 2>/dev/null || shift $#
dpis=("$@"); [[ ${#dpis[@]} -gt 0 ]] || dpis=(150 300)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

documents=()
if command -v groff > /dev/null; then
  for page in groff groff_diff groff_hdtbl; do zcat "/usr/share/man/man7/$page.7.gz" > "$work/$page.7"; done
  groff -man -Tps "$work/groff.7" "$work/groff_diff.7" "$work/groff_hdtbl.7" > "$work/groff-manual.ps" 2>/dev/null
  documents+=("$work/groff-manual.ps")
else
  echo "groff is not installed: no groff manual"
fi
if command -v latex > /dev/null && command -v dvips > /dev/null; then
  cp "$here/article.tex" "$work/"
  (cd "$work" && latex -interaction=batchmode article.tex > /dev/null && dvips -q article.dvi -o latex-article.ps)
  documents+=("$work/latex-article.ps")
else
  echo "latex/dvips are not installed: no LaTeX article"
fi

gs_render() { echo "gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=png16m -dGraphicsAlphaBits=4 -dTextAlphaBits=4 -r$1 -sOutputFile=$work/gs-%d.png $2"; }
sinew_render() { echo "$sinew -q -r$1 -o $work/sinew-%d.png $2"; }
peak_kb() { /usr/bin/time -f %M -o "$work/mem" $1 > /dev/null 2> "$work/err"; local rc=$?; echo "$(tail -1 "$work/mem") $rc"; }

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-18s %5s %4s %8s %8s %6s %8s %8s %6s %8s %8s %6s  %s\n' \
  document pages dpi sinew_s gs_s ratio s_cpu g_cpu cpu_r s_MB gs_MB mem_r status
for document in "${documents[@]}"; do
  name=$(basename "$document" .ps)
  pages=$(grep -c '^%%Page:' "$document")
  for dpi in "${dpis[@]}"; do
    rm -f "$work"/sinew-*.png "$work"/gs-*.png
    read -r s_kb s_rc < <(peak_kb "$(sinew_render "$dpi" "$document")")
    s_pages=$(ls "$work"/sinew-*.png 2> /dev/null | wc -l)
    read -r g_kb g_rc < <(peak_kb "$(gs_render "$dpi" "$document")")
    g_pages=$(ls "$work"/gs-*.png 2> /dev/null | wc -l)
    status=ok
    [[ $s_rc == 0 ]] || status="SINEW FAILED rc=$s_rc: $(head -c 120 "$work/err" | tr '\n' ' ')"
    [[ $g_rc == 0 ]] || status="$status; gs failed rc=$g_rc"
    [[ $s_pages == "$g_pages" ]] || status="$status; pages sinew $s_pages gs $g_pages"
    if ! hyperfine -N -i --warmup 0 --runs "$runs" --export-json "$work/t.json" \
        "$(sinew_render "$dpi" "$document")" "$(gs_render "$dpi" "$document")" > /dev/null 2>&1; then
      printf '%-18s %5s %4s %s\n' "$name" "$pages" "$dpi" "hyperfine failed; $status"; continue
    fi
    /usr/bin/python3 - "$work/t.json" "$name" "$pages" "$dpi" "$s_kb" "$g_kb" "$status" <<'PY'
import json, sys
s, g = json.load(open(sys.argv[1]))["results"]
cpu = lambda r: r["user"] + r["system"]
name, pages, dpi, skb, gkb, status = sys.argv[2:]
print(f'{name:<18} {pages:>5} {dpi:>4} {s["mean"]:8.2f} {g["mean"]:8.2f} {s["mean"]/g["mean"]:6.2f} '
      f'{cpu(s):8.2f} {cpu(g):8.2f} {cpu(s)/cpu(g):6.2f} {int(skb)/1024:8.1f} {int(gkb)/1024:8.1f} '
      f'{int(skb)/int(gkb):6.2f}  {status}')
PY
  done
done
