#!/usr/bin/env bash
# Deterministic output (reliability.md §7 B.9): compiling the same input twice,
# from another directory and path, under another locale, time zone and umask,
# gives byte-identical binaries; so does --quantize.
#
#   deterministic.sh HSFANIM WORKDIR INPUT.xml...
set -euo pipefail
hsfanim=$1 work=$2
shift 2
rm -rf "$work"
mkdir -p "$work/a" "$work/b/deeper"
# A second locale: de_DE.UTF-8 when generated (hostile.locale does), else C.UTF-8.
other=C.UTF-8
locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$' && other=de_DE.UTF-8
failed=0
for input in "$@"; do
  name=$(basename "$input" .xml)
  for flags in "" "--quantize"; do
    (cd "$work/a" && LC_ALL=C TZ=UTC "$hsfanim" compile --quiet $flags -o "$name.hsfa" "$input")
    cp "$input" "$work/b/deeper/copy.xml"
    (cd "$work/b" && umask 077 && LC_ALL=$other TZ=Pacific/Chatham SOURCE_DATE_EPOCH=1 \
       "$hsfanim" compile --quiet $flags -o "deeper/$name.hsfa" deeper/copy.xml)
    if ! cmp -s "$work/a/$name.hsfa" "$work/b/deeper/$name.hsfa"; then
      echo "FAIL: $input ${flags:-exact}: the two compiles differ"
      failed=1
    fi
  done
done
[ "$failed" -eq 0 ] && echo "deterministic: $# inputs, exact and quantized, C/UTC against $other/Pacific/Chatham"
exit "$failed"
