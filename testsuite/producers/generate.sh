#!/bin/sh
# generate.sh OUTDIR [NAME...]: makes the producers corpus with the real programs, from the
# sources in sources/, into OUTDIR (the build tree; never the repository). Each NAME (default:
# all of them, see names.txt) becomes OUTDIR/NAME.ps, or OUTDIR/NAME.missing holding the reason
# when its producer is not installed. Debian's python (/usr/bin/python3, or $PRODUCERS_PYTHON)
# is the one with python3-cairo and python3-matplotlib.
here=$(cd "$(dirname "$0")" && pwd)
sources=$here/sources
out=$1
shift
[ -n "$out" ] || { echo "usage: generate.sh OUTDIR [NAME...]" >&2; exit 2; }
mkdir -p "$out" || exit 1
out=$(cd "$out" && pwd)
python=${PRODUCERS_PYTHON:-/usr/bin/python3}
[ $# -gt 0 ] || set -- $(cat "$here/names.txt")

missing() {  # name reason
  echo "$2" > "$out/$1.missing"
  echo "$1: skipped: $2"
}
need() {  # name program...: true when every program is installed
  name=$1
  shift
  for program in "$@"; do
    command -v "$program" >/dev/null 2>&1 || { missing "$name" "$program is not installed"; return 1; }
  done
}
need_module() {  # name module
  [ -x "$python" ] && "$python" -c "import $2" 2>/dev/null && return 0
  missing "$1" "$python cannot import $2"
  return 1
}
need_sty() {  # name file package: true when TeX finds the file
  kpsewhich "$2" >/dev/null 2>&1 && return 0
  missing "$1" "$2 is not installed ($3)"
  return 1
}
# name command...: runs the command (in a scratch folder) and keeps NAME.ps when it made one.
produce() {
  name=$1
  shift
  rm -f "$out/$name.ps" "$out/$name.missing"
  work=$(mktemp -d "${TMPDIR:-/tmp}/sinew-producers.XXXXXX") || exit 1
  if (cd "$work" && "$@") >"$work/log" 2>&1 && [ -s "$out/$name.ps" ]; then
    echo "$name: made $out/$name.ps"
  else
    rm -f "$out/$name.ps"
    echo "$name: the producer failed:" >&2
    cat "$work/log" >&2
    status=1
  fi
  rm -rf "$work"
}
latex_to_ps() {  # source output: latex twice (references), then dvips with Type 1 fonts
  cp "$sources/$1.tex" . && latex -interaction=batchmode "$1.tex" && latex -interaction=batchmode "$1.tex" &&
    dvips -q -Ppdf -o "$2" "$1.dvi"
}
pk_fonts_to_ps() {  # output: dvips with an empty font map, so every font is a 600-dpi PK font
  cp "$sources/pk_fonts.tex" . && latex -interaction=batchmode pk_fonts.tex && : > empty.map &&
    dvips -q -D 600 -u empty.map -o "$1" pk_fonts.dvi
}
# A PDF for poppler: Ghostscript's pdfwrite of the groff -ms article (the shadings' PDF is
# cairo's, from sources/cairo_gradients.py).
pdftops_of_ms() {  # level output
  groff -ms -Tps "$sources/article.ms" > article.ps &&
    gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=pdfwrite -sOutputFile=article.pdf article.ps &&
    pdftops "-$1" article.pdf "$2"
}

# ImageMagick EPS of built-in images: a photograph (rose:) and a bilevel logo (logo:) for fax.
imagemagick_eps() {  # level compression image output
  case $3 in
    photo) convert rose: -resize 300% source.png ;;
    bilevel) convert logo: -resize 40% -monochrome source.png ;;
  esac && convert source.png -compress "$2" "$1:$4"
}
# A DOS-binary EPS: ImageMagick's EPS of the photograph with a TIFF preview, wrapped by a script.
dos_eps() {  # output
  convert rose: -resize 300% source.png && convert source.png -compress lzw eps3:plain.eps &&
    convert source.png -resize 25% -compress none preview.tif &&
    "$python" "$sources/wrap_dos_eps.py" plain.eps preview.tif "$1"
}

status=0
for name in "$@"; do
  case $name in
    groff-man) need $name groff && produce $name sh -c "groff -man -Tps '$sources/manual.1' > '$out/$name.ps'" ;;
    groff-ms) need $name groff && produce $name sh -c "groff -ms -Tps '$sources/article.ms' > '$out/$name.ps'" ;;
    enscript) need $name enscript &&
      produce $name enscript -q -G -E --color -o "$out/$name.ps" "$sources/cairo_text.py" "$sources/manual.1" ;;
    a2ps) need $name a2ps && produce $name a2ps -q -o "$out/$name.ps" "$sources/cairo_text.py" "$sources/article.tex" ;;
    cairo) need_module $name cairo && produce $name "$python" "$sources/cairo_text.py" "$out/$name.ps" ;;
    matplotlib-type3|matplotlib-type42)
      need_module $name matplotlib &&
        produce $name "$python" "$sources/matplotlib_plot.py" "${name#matplotlib-type}" "$out/$name.ps" ;;
    latex-article) need $name latex dvips kpsewhich && need_sty $name lmodern.sty "lmodern" &&
      produce $name latex_to_ps article "$out/$name.ps" ;;
    latex-tikz-shading|latex-tikz-patterns) need $name latex dvips kpsewhich &&
      need_sty $name tikz.sty texlive-pictures && produce $name latex_to_ps "tikz_${name#latex-tikz-}" "$out/$name.ps" ;;
    latex-pk-fonts) need $name latex dvips mktexpk mf && produce $name pk_fonts_to_ps "$out/$name.ps" ;;
    pdftops-level2|pdftops-level3)
      need $name pdftops groff gs && produce $name pdftops_of_ms "${name#pdftops-}" "$out/$name.ps" ;;
    ps2write) need $name groff gs &&
      produce $name sh -c "groff -man -Tps '$sources/manual.1' > man.ps && gs -q -dSAFER -dBATCH -dNOPAUSE -sDEVICE=ps2write -sOutputFile='$out/$name.ps' man.ps" ;;
    imagemagick-eps3-lzw) need $name convert && produce $name imagemagick_eps eps3 lzw photo "$out/$name.ps" ;;
    imagemagick-eps2-rle) need $name convert && produce $name imagemagick_eps eps2 rle photo "$out/$name.ps" ;;
    imagemagick-eps3-jpeg) need $name convert && produce $name imagemagick_eps eps3 jpeg photo "$out/$name.ps" ;;
    imagemagick-eps2-group4) need $name convert && produce $name imagemagick_eps eps2 group4 bilevel "$out/$name.ps" ;;
    imagemagick-eps3-fax) need $name convert && produce $name imagemagick_eps eps3 fax bilevel "$out/$name.ps" ;;
    dos-eps) need $name convert && produce $name dos_eps "$out/$name.ps" ;;
    cairo-gradients) need_module $name cairo &&
      produce $name "$python" "$sources/cairo_gradients.py" ps "$out/$name.ps" ;;
    pdftocairo-shadings|pdftops-level3-shadings)
      if [ $name = pdftocairo-shadings ]; then convert="pdftocairo -ps"; else convert="pdftops -level3"; fi
      need $name ${convert%% *} && need_module $name cairo &&
        produce $name sh -c "'$python' '$sources/cairo_gradients.py' pdf gradients.pdf && $convert gradients.pdf '$out/$name.ps'" ;;
    *) echo "generate.sh: no producer called $name" >&2; status=2 ;;
  esac
done
exit $status
