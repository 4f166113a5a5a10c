# bash completion for sinew (installed as share/bash-completion/completions/sinew).
_sinew() {
  local cur prev words cword
  _init_completion -n = || return
  local devices="png16m png16 png256 pngalpha png16malpha png48 pnggray pngmono pngmonod tiff24nc tiff12nc tiff48nc exr gif pdfwrite svg eps2write"
  local papers="a0 a1 a2 a3 a4 a5 a6 b5 letter legal ledger tabloid 11x17 executive"
  if [[ ${words[1]} == test ]]; then
    case $prev in
      --junit|--harness) _filedir; return ;;
      --against) COMPREPLY=($(compgen -W "gs" -- "$cur")); return ;;
      -j|--jobs|--timeout) return ;;
    esac
    if [[ $cur == -* ]]; then
      COMPREPLY=($(compgen -W "-j --jobs --junit --against --timeout --harness --help" -- "$cur"))
    else
      _filedir ps
    fi
    return
  fi
  if [[ ${words[1]} == batch ]]; then
    case $prev in
      --report|--manifest) _filedir; return ;;
      -o|-j|--jobs|-r|--fps|--threads|--max-memory|--max-ops|--timeout) return ;;
    esac
    if [[ $cur == -* ]]; then
      COMPREPLY=($(compgen -W "-o -j --jobs --report --manifest --force -q --help -r -g -sDEVICE=
        -dEPSCrop -dFirstPage= -dLastPage= -dNOSAFER --draft --threads --max-memory --max-ops --timeout" -- "$cur"))
      [[ ${COMPREPLY-} == *= ]] && compopt -o nospace
    else
      _filedir '@(ps|eps|epsf|PS|EPS)'
    fi
    return
  fi
  if [[ ${words[1]} == serve ]]; then
    case $prev in
      --strokes|--web) _filedir -d; return ;;
      --host|--port|-j|--queue|--max-body|--max-memory|--max-ops|--timeout|--threads) return ;;
    esac
    COMPREPLY=($(compgen -W "--host --port --strokes --web -j --queue --max-body --max-memory --max-ops
      --timeout --threads --help" -- "$cur"))
    return
  fi
  case $prev in
    -o) _filedir; return ;;
    --blend) COMPREPLY=($(compgen -W "encoded linear" -- "$cur")); return ;;
    -r|--fps|--threads|--max-memory|--max-ops|--timeout) return ;;
  esac
  case $cur in
    -sDEVICE=*) COMPREPLY=($(compgen -W "$devices" -- "${cur#-sDEVICE=}")); return ;;
    -sPAPERSIZE=*) COMPREPLY=($(compgen -W "$papers" -- "${cur#-sPAPERSIZE=}")); return ;;
    -sOutputFile=*) cur=${cur#-sOutputFile=}; _filedir; return ;;
    -*)
      COMPREPLY=($(compgen -W "-o -sDEVICE= -sOutputFile= -sPAPERSIZE= -sFONTPATH= -r -g -q -I
        -dSAFER -dNOSAFER -dEPSCrop -dEPSFitPage -dNOEPS -dFirstPage= -dLastPage= -dTextAlphaBits=
        -dGraphicsAlphaBits= -dBATCH -dNOPAUSE --blend --draft --interactive --fps --threads
        --max-memory --max-ops --timeout --help --version" -- "$cur"))
      [[ ${COMPREPLY-} == *= ]] && compopt -o nospace
      return ;;
  esac
  if [[ $cword -eq 1 ]]; then
    COMPREPLY=($(compgen -W "test batch serve" -- "$cur"))
  fi
  _filedir '@(ps|eps|epsf|PS|EPS)'
}
complete -F _sinew sinew
