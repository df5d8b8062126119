#!/usr/bin/env bash
# Run directories never lose a user's data ("data loss"):
#  1. a directory crush did not write (no .crush_run marker) is never replaced (and --force is no option),
#     even when it holds a deck.yaml;
#  2. in a run directory of its own crush replaces only what it wrote: a user's file in it is refused;
#  3. a completed run survives a rerun that fails (exit 3): the new run stays in DIR.partial;
#  4. one process at a time: a second crush into a locked directory exits 2 naming the holder's pid;
#  5. a checkpoint of another run dropped into a run directory is never continued by --restart DIR
#     (the run identity is in the marker and in every checkpoint) and never deleted;
#  6. the swap goes through a name crush made: a user's DIR.old beside a rerun is never touched;
#  7. a user's DIR.partial (no marker, or files crush did not write) is refused, never wiped;
#  8. --out DIR/ (tab completion) is DIR; a folder name too long for DIR.partial is exit 2 up front;
#  9. a completed run that a restart extends survives the extension being interrupted: the
#     continuation stays in DIR.partial, and --restart DIR.partial goes on from it;
# 10. an --out that is a symbolic link (to a run directory) is refused, the link and its target kept.
set -uo pipefail
exe=$1; src=$2; work=$3
export OMP_PROC_BIND=false OMP_NUM_THREADS=1
rm -rf "$work"; mkdir -p "$work"
deck="$src/inputs/verification/sod.yaml"
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }

# 1. a user's project folder with a deck in it
mkdir -p "$work/proj"; cp "$deck" "$work/proj/deck.yaml"; echo "my thesis" > "$work/proj/thesis.txt"
"$exe" run "$work/proj/deck.yaml" --out "$work/proj" --quiet >/dev/null 2>"$work/e1"; rc=$?
[ $rc -eq 2 ] && grep -q "not a crush run directory" "$work/e1" && grep -q "my thesis" "$work/proj/thesis.txt" \
  && ok "a folder crush did not write is refused (exit 2), its files intact" \
  || bad "folder not refused: rc $rc, $(cat "$work/e1")"
# --force is no way round it: not an option at all (it used to be accepted and ignored)
"$exe" run "$work/proj/deck.yaml" --out "$work/proj" --quiet --force >/dev/null 2>"$work/e1"; rc=$?
[ $rc -eq 2 ] && grep -q "'--force' is not an option" "$work/e1" && grep -q "my thesis" "$work/proj/thesis.txt" \
  && ok "--force is refused as an option (exit 2), the folder intact" || bad "--force: rc $rc, $(cat "$work/e1")"
# 2. a note dropped into a run directory
"$exe" run "$deck" --out "$work/run" --quiet >/dev/null 2>&1 || bad "first run"
[ -f "$work/run/.crush_run" ] || bad "no .crush_run marker in a run directory"
echo "notes" > "$work/run/notes.txt"
"$exe" run "$deck" --out "$work/run" --quiet >/dev/null 2>"$work/e2"; rc=$?
[ $rc -eq 2 ] && grep -q "notes.txt" "$work/e2" && [ -f "$work/run/notes.txt" ] \
  && ok "a user's file in a run directory: refused naming it (exit 2), kept" || bad "notes: rc $rc $(cat "$work/e2")"
rm "$work/run/notes.txt"
# 3. a completed run, then a rerun that fails
cp "$work/run/summary.json" "$work/summary.before"
"$exe" run "$deck" --out "$work/run" --quiet --set debug.inject_nan_cycle=5 --set debug.inject_nan_field=zone_e \
  >/dev/null 2>"$work/e3"; rc=$?
[ $rc -eq 3 ] || bad "the failing rerun exited $rc, not 3"
cmp -s "$work/summary.before" "$work/run/summary.json" && grep -q '"completed"' "$work/run/summary.json" \
  && [ -f "$work/run.partial/summary.json" ] && grep -q "previous run in .*(completed) is kept" "$work/e3" \
  && ok "a failed rerun keeps the completed run; the failure is in run.partial" || bad "completed run lost: $(cat "$work/e3")"
# ... and a rerun that completes replaces it
"$exe" run "$deck" --out "$work/run" --quiet --set time.end=0.1 >/dev/null 2>&1 || bad "completing rerun"
grep -q '"final_time": 0.1' "$work/run/summary.json" && ok "a completed rerun replaces it" || bad "not replaced"
# 4. the lock
echo 4242 > "$work/run.lock"
flock -n "$work/run.lock" sleep 4 & holder=$!
sleep 0.5
"$exe" run "$deck" --out "$work/run" --quiet >/dev/null 2>"$work/e4"; rc=$?
[ $rc -eq 2 ] && grep -q "pid 4242" "$work/e4" && ok "a locked run directory: exit 2 naming the holder" \
  || bad "lock: rc $rc $(cat "$work/e4")"
wait $holder
"$exe" run "$deck" --out "$work/run" --quiet >/dev/null 2>&1 && ok "the lock is released with its holder" || bad "after the lock"
# 4b. a user's file that happens to be named DIR.lock is neither overwritten nor deleted
echo "my lock notes" > "$work/other.lock"
"$exe" run "$deck" --out "$work/other" --quiet >/dev/null 2>"$work/e4b"; rc=$?
[ $rc -eq 2 ] && grep -q "my lock notes" "$work/other.lock" && ok "a user's DIR.lock file: refused (exit 2), kept" \
  || bad "user lock file: rc $rc $(cat "$work/e4b")"
# 5. another run's checkpoint in a run directory
"$exe" run "$deck" --out "$work/a" --quiet --set checkpoint.every_cycles=40 --set checkpoint.keep=100 >/dev/null 2>&1 || bad "run a"
"$exe" run "$deck" --out "$work/b" --quiet --set checkpoint.every_cycles=40 --set checkpoint.keep=100 --set time.end=0.3 \
  >/dev/null 2>&1 || bad "run b"
bnew=$(ls "$work/b/checkpoints/" | sort | tail -1)
cp "$work/b/checkpoints/$bnew" "$work/a/checkpoints/"
"$exe" run --restart "$work/a" --quiet >/dev/null 2>"$work/e5"; rc=$?
grep -q "belongs to another run" "$work/e5" && [ -f "$work/a/checkpoints/$bnew" ] \
  && ok "another run's checkpoint: not continued (rc $rc: $(grep -o 'crush: error.*' "$work/e5" | cut -c1-80)), left in place" \
  || bad "foreign checkpoint: rc $rc $(cat "$work/e5")"
# 6. a user's backup named DIR.old survives reruns
"$exe" run "$deck" --out "$work/r6" --quiet >/dev/null 2>&1 || bad "r6 first run"
mkdir -p "$work/r6.old"; echo "my backup" > "$work/r6.old/mine.txt"
"$exe" run "$deck" --out "$work/r6" --quiet >/dev/null 2>&1 && "$exe" run "$deck" --out "$work/r6" --quiet >/dev/null 2>&1 \
  && grep -q "my backup" "$work/r6.old/mine.txt" && [ -z "$(ls -d "$work"/r6.crush-* 2>/dev/null)" ] \
  && ok "two reruns leave a user's DIR.old as it was (and no swap directory behind)" || bad "DIR.old touched"
# 7. a user's DIR.partial holding a summary.json (or a checkpoints folder) is not crush's staging
mkdir -p "$work/r7.partial"; echo thesis > "$work/r7.partial/thesis.tex"; echo '{}' > "$work/r7.partial/summary.json"
"$exe" run "$deck" --out "$work/r7" --quiet >/dev/null 2>"$work/e7"; rc=$?
[ $rc -eq 2 ] && grep -q "thesis" "$work/r7.partial/thesis.tex" && grep -q "not crush's staging" "$work/e7" \
  && ok "a user's DIR.partial with a summary.json: refused (exit 2), kept" || bad "user's DIR.partial: rc $rc $(cat "$work/e7")"
mkdir -p "$work/r7b.partial/checkpoints"; echo mine > "$work/r7b.partial/notes.txt"
"$exe" run "$deck" --out "$work/r7b" --quiet >/dev/null 2>"$work/e7b"; rc=$?
[ $rc -eq 2 ] && [ -f "$work/r7b.partial/notes.txt" ] && ok "a user's DIR.partial with a checkpoints folder: refused, kept" \
  || bad "user's DIR.partial/checkpoints: rc $rc $(cat "$work/e7b")"
# 8. a trailing slash is the same directory; an over-long name is refused before the run
"$exe" run "$deck" --out "$work/r8/" --quiet >/dev/null 2>"$work/e8"; rc=$?
[ $rc -eq 0 ] && [ -f "$work/r8/summary.json" ] && [ ! -e "$work/r8/.partial" ] \
  && ok "--out DIR/ writes DIR (rc 0)" || bad "trailing slash: rc $rc $(cat "$work/e8")"
"$exe" run "$deck" --out "$work/r8/" --quiet >/dev/null 2>&1 && [ -f "$work/r8/summary.json" ] \
  && ok "--out DIR/ over an existing run replaces it" || bad "trailing slash rerun"
long=$(printf 'x%.0s' $(seq 1 250))
"$exe" run "$deck" --out "$work/$long" --quiet >/dev/null 2>"$work/e8b"; rc=$?
[ $rc -eq 2 ] && grep -q "folder name is 250 bytes" "$work/e8b" && ! grep -q "internal error" "$work/e8b" \
  && ok "a 250-byte folder name: exit 2 before the run" || bad "long name: rc $rc $(cat "$work/e8b")"
# 9. extending a completed run, interrupted
"$exe" run "$src/inputs/sugar_continuum.yaml" --out "$work/ext" --quiet --set time.end=1 --set checkpoint.at_end=true >/dev/null 2>&1 \
  || bad "the run to extend"
"$exe" run --restart "$work/ext" --quiet --set time.end=5000 >/dev/null 2>"$work/e9" &
pid=$!; sleep 3; kill -INT $pid; wait $pid; rc=$?
st=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['status'], json.load(open(sys.argv[1]))['final_time'])" "$work/ext/summary.json" 2>/dev/null)
[ $rc -eq 130 ] && [ "$st" = "completed 1.0" ] && [ -f "$work/ext.partial/summary.json" ] && grep -q "is kept" "$work/e9" \
  && ok "an interrupted extension of a completed run: the run kept, the extension in DIR.partial" \
  || bad "extension interrupted: rc $rc, DIR now '$st', $(tail -2 "$work/e9")"
"$exe" run --restart "$work/ext.partial" --quiet --set time.end=60 >/dev/null 2>"$work/e10"; rc=$?
st=$(/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j['status'], j['final_time'])" "$work/ext/summary.json" 2>/dev/null)
[ $rc -eq 0 ] && [ "$st" = "completed 60.0" ] && [ ! -e "$work/ext.partial" ] && ok "--restart DIR.partial completes the extension into DIR" \
  || bad "restart from the partial extension: rc $rc, DIR '$st', $(tail -1 "$work/e10")"
# 10. --out a link to a run directory
"$exe" run "$deck" --out "$work/real" --quiet >/dev/null 2>&1 || bad "the run behind the link"
ln -s "$work/real" "$work/link"
"$exe" run "$deck" --out "$work/link" --quiet >/dev/null 2>"$work/e11"; rc=$?
[ $rc -eq 2 ] && grep -q "is a symbolic link" "$work/e11" && [ -L "$work/link" ] && [ -f "$work/real/summary.json" ] \
  && ok "--out a symbolic link: exit 2, the link and its run kept" || bad "--out a link: rc $rc $(tail -1 "$work/e11")"
exit $fail
