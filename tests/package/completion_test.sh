#!/usr/bin/env bash
# The bash completion (completion/hsfanim) run as bash runs it: COMP_WORDS
# set, the function called, COMPREPLY checked.
#   completion_test.sh COMPLETION_SCRIPT HSFANIM
set -u
source "$1"
prog=$2
failures=0
# expect "WORDS..." WANTED...: completing the last word offers every WANTED.
expect() {
    local line=$1
    shift
    read -r -a COMP_WORDS <<<"$line"
    [[ $line == *" " ]] && COMP_WORDS+=("")
    COMP_WORDS[0]=$prog
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _hsfanim "$prog"
    local w
    for w in "$@"; do
        if [[ " ${COMPREPLY[*]} " != *" $w "* ]]; then
            echo "FAIL: '$line' does not offer '$w' (offers: ${COMPREPLY[*]})"
            failures=$((failures + 1))
        fi
    done
}
expect "hsfanim " lint compile dump decompile play plot migrate explain
expect "hsfanim plot --" --target --animation --events --from --to
expect "hsfanim co" compile
expect "hsfanim lint --" --format --max-issues --Werror --hoops
expect "hsfanim compile --ch" --check
expect "hsfanim lint --format " text json sarif
expect "hsfanim explain TICK_N" TICK_NOT_INCREASING
expect "hsfanim lint --ignore TICK_NOT_" TICK_NOT_INCREASING
[ "$failures" -eq 0 ] && echo "all passed"
exit $((failures > 0))
