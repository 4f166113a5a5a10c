#!/bin/sh
# render.sh SINEW PSNR GS FILE DPI MIN: testsuite/render/compare_with_gs.sh for a file of the
# producers corpus, skipped (77) with the reason when generate.sh could not make it.
file=$4
if [ ! -s "$file" ]; then
  echo "$(basename "$file") was not made: $(cat "${file%.ps}.missing" 2>/dev/null || echo "run generate.sh"): skipped"
  exit 77
fi
exec "$(dirname "$0")/../render/compare_with_gs.sh" "$@"
