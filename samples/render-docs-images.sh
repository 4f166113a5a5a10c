#!/usr/bin/env bash
# Regenerates docs/images/*.png from the example programs in docs/examples/ (the pictures of
# docs/skeletal.md): each is cropped to its %%BoundingBox (-dEPSCrop) at 80 dpi.
# Usage: samples/render-docs-images.sh [path/to/sinew]   (default build/cli/sinew), from anywhere.
set -euo pipefail
cd "$(dirname "$0")/.."
sinew=${1:-build/cli/sinew}
mkdir -p docs/images
status=0
for f in docs/examples/*.ps; do
  name=$(basename "$f" .ps)
  [ "$name" = common ] && continue          # the shared definitions, not a picture
  flags=()
  [ "$name" = draft ] && flags=(--draft)    # draft.png shows the --draft rendering
  if "$sinew" -q -dNOSAFER -dEPSCrop -r80 "${flags[@]}" -o "docs/images/$name.png" "$f"; then
    echo "docs/images/$name.png"
  else
    echo "FAILED: $f" >&2
    status=1
  fi
done
# draft.ps once more without --draft, for the comparison in the reference
"$sinew" -q -dNOSAFER -dEPSCrop -r80 -o docs/images/draft-off.png docs/examples/draft.ps || status=1
exit $status
