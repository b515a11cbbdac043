# bash completion for stabgeom (installed as share/bash-completion/completions/stabgeom).
# The option lists are the commands' own: tests/install checks them against each
# `stabgeom COMMAND --help` of the build, both ways.
_stabgeom() {
  local cur prev words cword
  _init_completion 2>/dev/null || {
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD-1]}
    words=("${COMP_WORDS[@]}")
    cword=$COMP_CWORD
  }
  local commands="hurwitz region curve list check verify prove"
  local command="" w
  for w in "${words[@]:1:cword-1}"; do
    case " $commands " in *" $w "*) command=$w; break ;; esac
  done
  if [[ -z $command ]]; then
    COMPREPLY=($(compgen -W "$commands --help --version" -- "$cur"))
    return
  fi
  local options
  case $command in
    hurwitz) options="--help --json --gamma" ;;
    region) options="--help --plane --coeffs --section --gamma --seconds --json --boundary-points --svg --png --pdf --window --grid --seed" ;;
    curve) options="--help --plane --coeffs --section --gamma --seconds --parametric --range --json" ;;
    list) options="--help --json" ;;
    check) options="--help --params --seed --budget --threads --seconds --expect --no-prove --prove-effort --timeout --json" ;;
    verify) options="--help --all --seed --budget --method --threads --seconds --checkpoint --claims --prove --no-prove --prove-effort --timeout --store --no-store --out --json" ;;
    prove) options="--help --all --timeout --prove-effort --backend --seed --budget --threads --out --json" ;;
  esac
  case $prev in
    --svg | --png | --pdf | --checkpoint | --claims) COMPREPLY=($(compgen -f -- "$cur")); return ;;
    --out | --store) COMPREPLY=($(compgen -d -- "$cur")); return ;;
    --method) COMPREPLY=($(compgen -W "search random" -- "$cur")); return ;;
    --backend) COMPREPLY=($(compgen -W "z3 qepcad all" -- "$cur")); return ;;
    --expect) COMPREPLY=($(compgen -W "holds violated" -- "$cur")); return ;;
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$options" -- "$cur"))
  elif [[ $command == check || $command == verify || $command == prove ]]; then
    # Claim ids (the first column of `stabgeom list`), and claim files.
    local ids
    ids=$("${words[0]}" list 2>/dev/null | awk '/^[a-z0-9]/ {print $1}')
    COMPREPLY=($(compgen -W "$ids" -- "$cur") $(compgen -f -X '!*.toml' -- "$cur"))
  fi
}
complete -F _stabgeom stabgeom
