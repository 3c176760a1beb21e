# bash completion for phugoid. The commands, options and case-file keys are asked of phugoid itself
# (`phugoid --help`, `phugoid COMMAND --help`, `phugoid keys`), so they always match the binary.
# The values of the two keys that take names, after `--set KEY=` or `--vary KEY=` (a --vary list
# after its last comma): aircraft.engine's presets, condition.atmosphere's models, the MIL-F-8785C
# category and class, and the axes of dimensional derivatives.
_phugoid_key_values() {
    case $1 in
        aircraft.engine) echo "rocket ramjet supersonic_jet subsonic_jet turbofan turboprop piston" ;;
        condition.atmosphere) echo "isa constant_density" ;;
        flying_qualities.category) echo "A B C" ;;
        flying_qualities.class) echo "I II II-L II-C III IV" ;;
        dimensional_derivatives.axes) echo "body stability" ;;
    esac
}
_phugoid() {
    local cur prev cmd i
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD - 1]}
    cmd=""
    for ((i = 1; i < COMP_CWORD; i++)); do
        case ${COMP_WORDS[i]} in --lang) ((i++)) ;; -*) ;; *) cmd=${COMP_WORDS[i]}; break ;; esac
    done
    local bin=${COMP_WORDS[0]}
    if [[ $prev == --lang ]]; then
        mapfile -t COMPREPLY < <(compgen -W "en pt" -- "$cur")
        return
    fi
    if [[ -z $cmd ]]; then
        local commands
        commands=$("$bin" --help 2>/dev/null | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1}')
        mapfile -t COMPREPLY < <(compgen -W "$commands --help --version --strict --lang" -- "$cur")
        return
    fi
    # KEY=VALUE after --set or --vary: bash splits the word at '=' when COMP_WORDBREAKS has it (the
    # default), so the word typed is taken from the line itself.
    local line=${COMP_LINE:0:COMP_POINT}
    local word=${line##*[[:space:]]}
    local before=${line%"$word"}
    before=${before%"${before##*[![:space:]]}"}
    if [[ $word == *=* && ( ${before##*[[:space:]]} == --set || ${before##*[[:space:]]} == --vary ) ]]; then
        local key=${word%%=*} value=${word#*=} head="" v
        [[ ${before##*[[:space:]]} == --vary && $value == *,* ]] && head=${value%,*},
        # What bash replaces: the text after the last '=' when it splits there, else the whole word.
        local replaced="$key="
        [[ $COMP_WORDBREAKS == *=* ]] && replaced=""
        COMPREPLY=()
        for v in $(_phugoid_key_values "$key"); do
            [[ $v == "${value##*,}"* ]] && COMPREPLY+=("$replaced$head$v")
        done
        return
    fi
    # import: the source's program, then its files (AVL's .st, .run, .mass).
    if [[ $cmd == import && $prev == import ]]; then
        mapfile -t COMPREPLY < <(compgen -W "avl" -- "$cur")
        return
    fi
    case $prev in
        --atmosphere) mapfile -t COMPREPLY < <(compgen -W "isa constant_density" -- "$cur"); return ;;
        --run | --mass) compopt -o filenames 2>/dev/null; mapfile -t COMPREPLY < <(compgen -f -- "$cur"); return ;;
        --format) mapfile -t COMPREPLY < <(compgen -W "table csv tsv json" -- "$cur"); return ;;
        --model)
            local models="cg full etkin dimensional"
            [[ $cmd == export ]] && models="all full cg etkin dimensional"
            mapfile -t COMPREPLY < <(compgen -W "$models" -- "$cur"); return ;;
        --table)
            local tables="summary responses"
            [[ $cmd == export ]] && tables="matrices transfer_functions"
            [[ $cmd == identify ]] && tables="summary fit comparison"
            mapfile -t COMPREPLY < <(compgen -W "$tables" -- "$cur"); return ;;
        --set | --vary)
            local keys
            keys=$("$bin" keys --names 2>/dev/null)
            compopt -o nospace 2>/dev/null
            mapfile -t COMPREPLY < <(compgen -W "$keys" -S = -- "$cur")
            return ;;
        -o | --output) mapfile -t COMPREPLY < <(compgen -f -- "$cur"); return ;;
    esac
    if [[ $cur == -* ]]; then
        local options
        options=$("$bin" "$cmd" --help 2>/dev/null | grep -oE '^ +-[-a-zA-Z0-9,]+' | tr ',' '\n' | tr -d ' ')
        mapfile -t COMPREPLY < <(compgen -W "$options" -- "$cur")
        return
    fi
    # export's first word is the format
    if [[ $cmd == export && $prev == export ]]; then
        mapfile -t COMPREPLY < <(compgen -W "octave matlab python json csv" -- "$cur")
        return
    fi
    compopt -o filenames 2>/dev/null
    local files='!*.@(yaml|yml)'
    [[ $cmd == import ]] && files='!*.@(st|run|mass|ST|RUN|MASS)'
    mapfile -t COMPREPLY < <(compgen -f -X "$files" -- "$cur"; compgen -d -- "$cur")
}
complete -F _phugoid phugoid
