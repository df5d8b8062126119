#!/usr/bin/env bash
# Permission denied: EACCES is its own clear message naming the path and the reason --
# exit 2 when it is found before the run starts, exit 6 when a write fails mid-run -- never
# "internal error", and what was there survives. As root (the CI machines) the cases run as the
# unprivileged user nobody (setpriv), since root passes every permission check; skipped (77) only
# where neither is possible.
set -uo pipefail
exe=$1; src=$2; work=$3
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
rm -rf "$work"; mkdir -p "$work"; chmod 755 "$work"
as_user=()
if [ "$(id -u)" -eq 0 ]; then
  command -v setpriv >/dev/null || { echo "skip: root without setpriv"; exit 77; }
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  # the binary and the decks must be reachable by nobody
  "${as_user[@]}" test -x "$exe" && "${as_user[@]}" test -r "$src/inputs/verification/sod.yaml" \
    || { echo "skip: nobody cannot reach $exe"; exit 77; }
fi
run() { "${as_user[@]}" "$exe" "$@"; }
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
sod="$src/inputs/verification/sod.yaml"
mine="$work/mine"; mkdir -p "$mine"; [ ${#as_user[@]} -gt 0 ] && chown 65534:65534 "$mine"

# 1. --out in a directory the user may not write: exit 2 naming the path and the reason, nothing made
locked="$work/locked"; mkdir -p "$locked"; chmod 555 "$locked"
run run "$sod" --out "$locked/run" --quiet >/dev/null 2>"$work/e1"; rc=$?
[ $rc -eq 2 ] && grep -q "Permission denied" "$work/e1" && grep -q "$locked/run" "$work/e1" && ! grep -q "internal error" "$work/e1" \
  && ok "unwritable parent: exit 2: $(head -1 "$work/e1")" || bad "unwritable parent: exit $rc: $(cat "$work/e1")"
[ -z "$(ls -A "$locked")" ] || bad "something was made in the unwritable directory"

# 2. a deck the user may not read: exit 2 naming the file and the reason
cp "$sod" "$work/secret.yaml"; chmod 600 "$work/secret.yaml"
run run "$work/secret.yaml" --out "$mine/secret" --quiet >/dev/null 2>"$work/e2"; rc=$?
if [ "$(id -u)" -ne 0 ] || [ ${#as_user[@]} -gt 0 ]; then
  [ $rc -eq 2 ] && grep -q "Permission denied" "$work/e2" && grep -q "secret.yaml" "$work/e2" && ! grep -q "internal error" "$work/e2" \
    && ok "unreadable deck: exit 2: $(head -1 "$work/e2")" || bad "unreadable deck: exit $rc: $(cat "$work/e2")"
fi

# 3. a completed run of the user's own whose directory was then made read-only: the rerun is
#    refused (exit 2, or 6 if found mid-run) and the completed run is untouched
run run "$sod" --out "$mine/done" --quiet --set output.snapshot_times=[] >/dev/null 2>"$work/e3" || bad "first run: $(cat "$work/e3")"
cp "$mine/done/summary.json" "$work/summary.before"
chmod 555 "$mine/done"; chmod 555 "$mine"
run run "$sod" --out "$mine/done" --quiet >/dev/null 2>"$work/e4"; rc=$?
{ [ $rc -eq 2 ] || [ $rc -eq 6 ]; } && grep -q "Permission denied" "$work/e4" && ! grep -q "internal error" "$work/e4" \
  && ok "read-only completed run: exit $rc: $(head -1 "$work/e4")" || bad "read-only completed run: exit $rc: $(cat "$work/e4")"
cmp -s "$work/summary.before" "$mine/done/summary.json" && ok "the completed run survives" || bad "the completed run was touched"
chmod 755 "$mine" "$mine/done"

# 4. mid-run: the run's .partial loses its write permission while the run goes on; the next write
#    fails with exit 6 naming the file and "Permission denied"
deck="$src/inputs/verification/sedov.yaml"
run run "$deck" --out "$mine/mid" --quiet --set "output.snapshot_times=[0.9]" --set time.end=1.0 >/dev/null 2>"$work/e5" &
pid=$!
for i in $(seq 1 400); do [ -f "$mine/mid.partial/deck.yaml" ] && break; sleep 0.01; done
chmod 555 "$mine/mid.partial"
wait $pid; rc=$?
chmod 755 "$mine/mid.partial" 2>/dev/null
if [ -f "$mine/mid/summary.json" ] && [ $rc -eq 0 ]; then
  echo "note mid-run: the run finished before its directory could be locked (exit 0); case not exercised"
else
  [ $rc -eq 6 ] && grep -q "Permission denied" "$work/e5" && ! grep -q "internal error" "$work/e5" \
    && ok "mid-run: exit 6: $(head -1 "$work/e5")" || bad "mid-run: exit $rc: $(cat "$work/e5")"
fi
exit $fail
