#!/usr/bin/env bash
# The product has no fuzz mode (reliability.md §7 C.8): the fuzz targets keep
# their shortcuts to themselves (fuzz_runtime reseals its input rather than
# skipping the checksum; the XML targets lower limits through LoadOptions),
# and this test proves that nothing of fuzzing reached a product binary:
#   - no fuzzing entry point or engine symbol (LLVMFuzzerTestOneInput,
#     LLVMFuzzerInitialize, libFuzzer's, AFL++'s, SanitizerCoverage's hooks)
#     and no FUZZING_BUILD_MODE marker in `hsfanim` or the libraries given;
#   - the checksum is checked: a compiled file with one bit flipped in its
#     body is refused by `hsfanim dump` and `hsfanim play` with the "damaged"
#     error, and the untouched file is accepted.
#
#   no_fuzz_mode.sh NM HSFANIM INPUT.xml WORKDIR [LIBRARY...]
set -euo pipefail
nm=$1 hsfanim=$2 input=$3 work=$4
shift 4
failed=0
fail() { echo "FAIL: $*"; failed=1; }

for bin in "$hsfanim" "$@"; do
  symbols=$("$nm" -A "$bin" 2>/dev/null || true)
  [ -n "$symbols" ] || symbols=$("$nm" -D -A "$bin")
  hits=$(grep -E 'LLVMFuzzer|__libfuzzer|fuzzer::|__afl_|__sanitizer_cov_(trace|8bit|pcs|bool)' <<<"$symbols" || true)
  [ -z "$hits" ] || fail "fuzzing symbols in $bin:"$'\n'"$(head -n 5 <<<"$hits")"
  if grep -aq 'FUZZING_BUILD_MODE' "$bin"; then fail "$bin holds the FUZZING_BUILD_MODE marker"; fi
done

rm -rf "$work"
mkdir -p "$work"
"$hsfanim" compile -o "$work/good.hsfa" "$input" >/dev/null
"$hsfanim" dump "$work/good.hsfa" >/dev/null || fail "dump refuses the untouched file"
# One bit in the middle of the FlatBuffer, far from the trailer at the end.
size=$(stat -c %s "$work/good.hsfa")
python3 - "$work/good.hsfa" "$work/flipped.hsfa" "$((size / 2))" <<'PY'
import sys
data = bytearray(open(sys.argv[1], 'rb').read())
data[int(sys.argv[3])] ^= 0x10
open(sys.argv[2], 'wb').write(data)
PY
for cmd in dump play; do
  set +e
  out=$("$hsfanim" "$cmd" "$work/flipped.hsfa" 2>&1)
  rc=$?
  set -e
  [ "$rc" -ne 0 ] || fail "hsfanim $cmd accepts a file with a flipped bit (exit 0)"
  grep -q 'checksum does not match' <<<"$out" || fail "hsfanim $cmd: no checksum error for a flipped bit:"$'\n'"$out"
done
[ "$failed" -eq 0 ] && echo "no fuzz mode: $hsfanim $*"
exit "$failed"
