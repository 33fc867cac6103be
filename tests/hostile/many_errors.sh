#!/usr/bin/env bash
# tests/hostile/many_errors.sh HSFANIM WORKDIR: many errors (reliability.md
# §7 A.6). A document with 200 000 invalid attribute values, each with its
# own message (so that folding of identical findings does not hide the cap),
# and as many again with one shared message (so that folding does): lint
# with --max-issues 100 prints exactly 100 diagnostics, then the count of
# the rest, then the totals, and exits 1. The input is generated here, not
# committed. Speed is not asserted here (tests/bench measures it): the ctest
# TIMEOUT only stops a run that has gone quadratic.
set -euo pipefail

hsfanim=$1
work=$2
mkdir -p "$work"
input=$work/many_errors.xml
out=$work/many_errors.out
fail() { echo "many_errors: $*" >&2; exit 1; }

{
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo '<Animdef>'
    # xs:integer refuses "x<N>": 200 000 distinct SCHEMA_INVALID messages.
    awk 'BEGIN { for (i = 1; i <= 200000; ++i) printf "<Sensor Delay=\"x%d\"/>\n", i }'
    # xs:boolean refuses "2": 200 000 identical ones, folded after the third.
    awk 'BEGIN { for (i = 1; i <= 200000; ++i) print "<Sensor Active=\"2\"/>" }'
    echo '</Animdef>'
} >"$input"

rc=0
"$hsfanim" lint --max-issues 100 --no-source "$input" >"$out" 2>&1 || rc=$?
[[ $rc == 1 ]] || fail "exit status $rc, expected 1 (errors in the input)"

shown=$(grep -c '\[SCHEMA_INVALID\]$' "$out" || true)
[[ $shown == 100 ]] || fail "$shown diagnostics shown, expected 100 (--max-issues 100)"
grep -q "^${input}:3:[0-9]*:\? error: .*'x1'.*\[SCHEMA_INVALID\]$" "$out" ||
    fail "the first diagnostic is not the first bad value (line 3)"
# 400 000 errors (and the semantic rules' warnings about the empty sensors):
# 100 shown, none folded into them (the distinct ones come first and fill
# the cap), every other one counted.
totals=$(tail -n 1 "$out")
[[ $totals =~ ^400000\ errors,\ ([0-9]+)\ warnings,\ 0\ notes\ in\ 1\ file\ \(1\ checked\)$ ]] ||
    fail "wrong totals: $totals"
grep -qx "$((400000 + BASH_REMATCH[1] - 100)) more not shown (--max-issues)" "$out" ||
    fail "no (or a wrong) count of the diagnostics not shown"
[[ $(wc -l <"$out") == 102 ]] || fail "$(wc -l <"$out") lines of output, expected 102"
echo "many_errors: ok"
