#!/bin/sh
# check.sh SINEW COLOR_PIXELS FILE: runs the checks FILE declares in comment lines
#   %check OPTIONS ; R G B MIN MAX [x0 y0 x1 y1]
#       renders page 1 with `sinew -q OPTIONS`, which must exit 0, and counts the pixels within
#       48 of the colour R G B (0..255) in the box of pixels (whole page by default): the count
#       must lie in MIN..MAX
#   %check OPTIONS ; stderr TEXT
#       the same run must write TEXT (a fixed string) to stderr exactly once
sinew=$1 counter=$2 file=$3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sinew-check.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
status=0 checks=0
grep '^%check ' "$file" >"$tmp/checks"
while IFS= read -r line; do
  checks=$((checks + 1))
  options=$(printf '%s' "$line" | sed 's/^%check \([^;]*\);.*/\1/')
  test=$(printf '%s' "$line" | sed 's/^[^;]*; *//')
  rm -f "$tmp"/page-*.png
  # shellcheck disable=SC2086  # the options are words
  "$sinew" -q $options -o "$tmp/page-%d.png" "$file" </dev/null >/dev/null 2>"$tmp/err"
  code=$?
  if [ "$code" -ne 0 ] || [ ! -s "$tmp/page-1.png" ]; then
    echo "FAIL $options: exit $code, page ${tmp}/page-1.png missing or not:"; cat "$tmp/err"
    status=1
    continue
  fi
  case $test in
    stderr\ *)
      text=${test#stderr }
      found=$(grep -cF "$text" "$tmp/err")
      if [ "$found" -eq 1 ]; then echo "ok   $options: stderr says \"$text\" once"
      else echo "FAIL $options: stderr says \"$text\" $found times:"; cat "$tmp/err"; status=1; fi
      ;;
    *)
      set -- $test
      r=$1 g=$2 b=$3 min=$4 max=$5
      shift 5
      count=$("$counter" "$tmp/page-1.png" "$r" "$g" "$b" "$@") || exit 1
      if [ "$count" -ge "$min" ] && [ "$count" -le "$max" ]; then
        echo "ok   $options: $count pixels of $r $g $b $* (wanted $min..$max)"
      else
        echo "FAIL $options: $count pixels of $r $g $b $* (wanted $min..$max)"; status=1
      fi
      ;;
  esac
done <"$tmp/checks"
[ "$checks" -gt 0 ] || { echo "no %check line in $file"; exit 1; }
exit $status
