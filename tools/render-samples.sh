#!/usr/bin/env bash
# Sets up, builds, and renders every sample page program in samples/ to out/ (PNG and PDF), and
# the animation sample as an animated GIF.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target sinew
mkdir -p out
status=0
for f in samples/*.ps; do
  name=$(basename "$f" .ps)
  if build/cli/sinew -q -dNOSAFER -r144 -o "out/$name-%d.png" "$f" && \
     build/cli/sinew -q -dNOSAFER -o "out/$name.pdf" "$f"; then
    echo "rendered $f"
  else
    echo "FAILED: $f" >&2
    status=1
  fi
done
# The keyframed fish as an animation: its 8 frames, without the contact sheet (page 9).
if build/cli/sinew -q -dNOSAFER -r144 -dLastPage=8 --fps 10 -o out/animation.gif samples/animation.ps; then
  echo "rendered samples/animation.ps as out/animation.gif"
else
  echo "FAILED: samples/animation.ps as GIF" >&2
  status=1
fi
exit $status
