#!/usr/bin/env bash
# Output that cannot be written: a full disk and a read-only filesystem are their own
# errors naming the file and the system's reason -- exit 6 (or 2 when nothing could be started) --
# never "internal error" or a crash, and a completed run already in --out survives the failed rerun.
# Needs a small tmpfs (mount; run as root): skipped (77) where mounting is not allowed.
set -uo pipefail
exe=$1; src=$2; work=$3
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
rm -rf "$work"; mkdir -p "$work/mnt"
mnt="$work/mnt"
mount -t tmpfs -o size=1m tmpfs "$mnt" 2>/dev/null || { echo "skip: cannot mount a tmpfs here"; exit 77; }
trap 'umount "$mnt" 2>/dev/null' EXIT
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
sod="$src/inputs/verification/sod.yaml"

# 1. a completed run fits (no snapshots: ~50 kB)
"$exe" run "$sod" --out "$mnt/a" --quiet --set output.snapshot_times=[] >/dev/null 2>"$work/e0" || bad "first run: $(cat "$work/e0")"
cp "$mnt/a/summary.json" "$work/summary.before"
# 2. fill the disk, then rerun into it with snapshots: the run stops with exit 6 naming the file
dd if=/dev/zero of="$mnt/filler" bs=4k 2>/dev/null
"$exe" run "$sod" --out "$mnt/a" --quiet >/dev/null 2>"$work/e1"; rc=$?
[ $rc -eq 6 ] || bad "disk full: exit $rc, not 6: $(cat "$work/e1")"
grep -q "No space left on device\|no space left" "$work/e1" && grep -q "$mnt/a" "$work/e1" \
  && ! grep -q "internal error" "$work/e1" && ok "disk full: exit 6 naming the file and the reason: $(head -1 "$work/e1")" \
  || bad "disk full message: $(cat "$work/e1")"
cmp -s "$work/summary.before" "$mnt/a/summary.json" && ok "the completed run in --out survives the failed rerun" \
  || bad "the completed run was touched"
ls "$mnt"/a/*.tmp "$mnt"/a.partial/*.tmp >/dev/null 2>&1 && bad "a half-written .tmp was left behind" || ok "no half-written temporary left"
# 3. a read-only filesystem: refused before anything is written
rm -f "$mnt/filler"
mount -o remount,ro "$mnt" 2>/dev/null || { echo "skip: cannot remount read-only"; exit $fail; }
"$exe" run "$sod" --out "$mnt/b" --quiet >/dev/null 2>"$work/e2"; rc=$?
{ [ $rc -eq 2 ] || [ $rc -eq 6 ]; } && grep -q "Read-only file system" "$work/e2" && ! grep -q "internal error" "$work/e2" \
  && ok "read-only: exit $rc: $(head -1 "$work/e2")" || bad "read-only: exit $rc: $(cat "$work/e2")"
exit $fail
