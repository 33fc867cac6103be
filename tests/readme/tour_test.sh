#!/usr/bin/env bash
# readme.tour: runs the README's tour (the sh block between <!-- tour:begin -->
# and <!-- tour:end -->) as a new user would, with this build's hsfanim on
# PATH, in a scratch directory that sees the repository's corpus/ and docs/.
# Every command must succeed; the files the tour says it writes must exist.
#   tour_test.sh README HSFANIM WORK_DIR
set -euo pipefail
readme=$1 hsfanim=$2 work=$3
root=$(cd "$(dirname "$readme")" && pwd)
rm -rf "$work"
mkdir -p "$work/bin"
ln -s "$hsfanim" "$work/bin/hsfanim"
ln -s "$root/corpus" "$work/corpus"
sed -n '/<!-- tour:begin -->/,/<!-- tour:end -->/p' "$readme" | sed '1,2d;$d' | sed '$d' >"$work/tour.sh"
[ -s "$work/tour.sh" ] || { echo "no tour block in $readme"; exit 1; }
cd "$work"
PATH="$work/bin:$PATH" bash -euo pipefail -x tour.sh >tour.out 2>&1 || { cat tour.out; echo "the tour failed"; exit 1; }
for f in out/door.hsfa out/wheels.hsfa wheels.json door.xml restart.xml door.svg; do
  [ -s "$f" ] || { cat tour.out; echo "the tour did not write $f"; exit 1; }
done
grep -q "SPATH:MODEL" tour.out || { cat tour.out; echo "play printed no target"; exit 1; }
echo "the tour ran: $(grep -c '^+ hsfanim' tour.out) commands"
