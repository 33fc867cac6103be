#!/usr/bin/env bash
# `hsfanim compile` writes its output atomically (compiler/tool/atomic_file.h):
# proven here by injecting failures and SIGKILL into the system calls of the
# write with strace (reliability.md §7 D). For every case the output path
# holds either the old file or the complete new one, never anything else;
# an injected error exits 3 and leaves no temporary file behind; a kill may
# leave a temporary file (nothing can remove it) but never touches the output.
#
#   atomic_output.sh HSFANIM STRACE WORKDIR INPUT.xml
#
# Exit 0 pass, 1 fail, 77 skip (no strace, or ptrace is not allowed here).
set -u
hsfanim=$1 strace=$2 work=$3 input=$4

if [ ! -x "$strace" ] || ! "$strace" -f -o /dev/null true 2>/dev/null; then
  echo "SKIP: strace cannot run here"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
out=$work/out.hsfa
fresh=$work/fresh.hsfa
old=$work/old.bytes
printf 'the old output, which must survive\n' >"$old"
"$hsfanim" compile --quiet -j1 "$input" -o "$fresh" || { echo "FAIL: the input does not compile"; exit 1; }

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# case NAME INJECT EXPECT_STATUS EXPECT_CONTENT(old|new) TEMP(left|none)
case_() {
  local name=$1 inject=$2 want_status=$3 want=$4 temp=$5
  rm -f "$work"/.out.hsfa.* "$out"
  cp "$old" "$out"
  # (in a subshell, so that bash does not report the killed job)
  ("$strace" -f -qq -o /dev/null -e inject="$inject" \
    "$hsfanim" compile -j1 "$input" -o "$out" >"$work/$name.log" 2>&1) 2>/dev/null
  local status=$? before=$failures
  [ "$status" -eq "$want_status" ] || fail "$name: exit $status, expected $want_status ($(head -c 300 "$work/$name.log"))"
  local expected=$old
  [ "$want" = new ] && expected=$fresh
  cmp -s "$out" "$expected" || fail "$name: the output is neither untouched nor complete (expected the $want file)"
  local left
  left=$(find "$work" -maxdepth 1 -name '.out.hsfa.*' | wc -l)
  if [ "$temp" = none ] && [ "$left" -ne 0 ]; then fail "$name: a temporary file was left behind"; fi
  if [ "$status" -eq 3 ] && ! grep -q 'IO_CANNOT_WRITE' "$work/$name.log"; then
    fail "$name: exit 3 without an IO_CANNOT_WRITE diagnostic"
  fi
  [ "$failures" -eq "$before" ] && echo "ok: $name (exit $status, $want output, $left temporary file(s))"
}

# Injected errors: exit 3, the old file intact, no temporary file.
case_ enospc_write  'write:error=ENOSPC:when=1'  3 old none
case_ eio_write     'write:error=EIO:when=1'     3 old none
case_ eio_fsync     'fsync:error=EIO:when=1'     3 old none
case_ eperm_fchmod  'fchmod:error=EPERM:when=1'  3 old none
case_ exdev_rename  'rename,renameat,renameat2:error=EXDEV:when=1'  3 old none
# The temporary file's openat(2) (mkstemp), counted in a traced run: the
# dynamic loader's opens come first, and their number is the system's.
n=$("$strace" -f -qq -e trace=openat -o "$work/openat.trace" "$hsfanim" compile -j1 "$input" -o "$out" >/dev/null 2>&1
    grep -n '\.out\.hsfa\.' "$work/openat.trace" | head -n 1 | cut -d: -f1)
if [ -n "$n" ]; then
  case_ eacces_temp "openat:error=EACCES:when=$n" 3 old none
else
  fail "eacces_temp: no openat of a temporary file in the traced run"
fi
# After the rename the new file is in place; a failing directory sync is
# still reported, since the rename may not be durable.
case_ eio_dir_fsync 'fsync:error=EIO:when=2'     3 new none
# Killed at each step: the old file until the rename, the new one after it.
case_ kill_write    'write:signal=KILL:when=1'   137 old left
case_ kill_fsync    'fsync:signal=KILL:when=1'   137 old left
case_ kill_rename   'rename,renameat,renameat2:signal=KILL:when=1'  137 old left
case_ kill_dir_sync 'fsync:signal=KILL:when=2'   137 new none

# Killed at every call, not only the first (reliability.md §7 D.1): for each
# syscall family, the calls a compile makes are counted in a traced run, and
# the compile is killed at the K-th for every K. The output must then be the
# old file or the complete new one; a temporary file may be left.
kill_every() {
  local family=$1 calls k status
  "$strace" -f -qq -e trace="$family" -o "$work/$2.trace" "$hsfanim" compile -j1 "$input" -o "$out" >/dev/null 2>&1
  calls=$(grep -cE "(^|[[:space:]])(${family//,/|})\(" "$work/$2.trace")
  [ "$calls" -gt 0 ] || { fail "kill_every $2: the traced compile made no $family call"; return; }
  for ((k = 1; k <= calls; k++)); do
    rm -f "$work"/.out.hsfa.* "$out"
    cp "$old" "$out"
    ("$strace" -f -qq -o /dev/null -e inject="$family:signal=KILL:when=$k" \
      "$hsfanim" compile -j1 "$input" -o "$out" >"$work/$2.$k.log" 2>&1) 2>/dev/null
    status=$?
    [ "$status" -eq 137 ] || fail "kill_every $2: call $k: exit $status, expected 137 (killed)"
    cmp -s "$out" "$old" || cmp -s "$out" "$fresh" ||
      fail "kill_every $2: killed at call $k, the output is neither the old file nor the new one"
  done
  echo "ok: killed at each of the $calls $2 call(s) of a compile, the output was the old or the new file"
}
kill_every write,pwrite64,writev write
kill_every fsync,fdatasync fsync
kill_every rename,renameat,renameat2 rename

# New files get the mode any new file gets (umask applied), not mkstemp's 0600.
for mask in 022 077 002; do
  rm -f "$out"
  (umask "$mask" && "$hsfanim" compile --quiet -j1 "$input" -o "$out") || fail "umask $mask: compile failed"
  want=$(printf '%o' $((0666 & ~8#$mask)))
  got=$(stat -c '%a' "$out")
  [ "$got" = "$want" ] || fail "umask $mask: mode $got, expected $want"
done
echo "ok: modes under umask 022, 077, 002"

# A failed compile (errors in the input) leaves an existing output as it was.
cp "$old" "$out"
printf '<Animdef><Animation Name="a" Target="SPATH:M/a"><Timeline>0 10 5</Timeline><PosInterpolator>[0 0 0] [1 1 1] [2 2 2]</PosInterpolator></Animation></Animdef>\n' >"$work/bad.xml"
"$hsfanim" compile --quiet "$work/bad.xml" -o "$out"
[ $? -eq 1 ] || fail "bad input: expected exit 1"
cmp -s "$out" "$old" || fail "bad input: the old output was touched"
echo "ok: a failed compile leaves the old output"

# A symlink at the output path is replaced by the new file; the file it
# pointed to is left as it was (atomic_file.h: the link itself is replaced).
rm -f "$out"
cp "$old" "$work/link-target"
ln -s link-target "$out"
"$hsfanim" compile --quiet -j1 "$input" -o "$out" || fail "symlink: compile failed"
[ -L "$out" ] && fail "symlink: the output is still a symlink"
cmp -s "$out" "$fresh" || fail "symlink: the output is not the compiled file"
cmp -s "$work/link-target" "$old" || fail "symlink: the link's target was written through"
echo "ok: a symlink at the output path is replaced, its target untouched"

[ "$failures" -eq 0 ] || { echo "$failures failure(s)"; exit 1; }
echo "all passed"
