#!/usr/bin/env bash
# Every command answers --help (exit 0, its own usage on stdout); the table commands refuse what
# they do not take (exit 2); crush keys FILTER filters; --threads N sets the run's threads.
#   check_help.sh CRUSH SOURCE_DIR SCRATCH
set -uo pipefail
exe=$1 src=$2 work=$3
export OMP_PROC_BIND=false
rm -rf "$work" && mkdir -p "$work"
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
for h in --help -h help; do
  out=$("$exe" $h 2>/dev/null); rc=$?
  [ $rc -eq 0 ] && echo "$out" | grep -q "crush run DECK" && ok "crush $h: exit 0 with the usage" || bad "crush $h: rc $rc"
done
for c in run check keys fields columns exit-codes pack; do
  out=$("$exe" $c --help 2>/dev/null); rc=$?
  [ $rc -eq 0 ] && echo "$out" | grep -q "crush $c" && ok "crush $c --help: exit 0" || bad "crush $c --help: rc $rc: $out"
done
for c in sweep calibrate extract; do
  out=$("$exe" $c --help 2>&1); rc=$?
  [ $rc -eq 0 ] && echo "$out" | grep -q -- "--out" && ok "crush $c --help: exit 0 with its options" || bad "crush $c --help: rc $rc"
done
"$exe" run --help | grep -q -- "--threads N" && ok "crush run --help names --threads" || bad "no --threads in run --help"
n_all=$("$exe" keys | grep -c '^[a-z]'); n_str=$("$exe" keys strength | grep -c '^[a-z]')
[ "$n_str" -gt 3 ] && [ "$n_str" -lt "$n_all" ] && [ -z "$("$exe" keys strength | grep '^[a-z]' | grep -v strength)" ] \
  && ok "crush keys strength: $n_str of $n_all keys, each holding 'strength'" || bad "keys filter: $n_str of $n_all"
"$exe" keys nosuchkey >/dev/null 2>&1; [ $? -eq 2 ] && ok "crush keys with a filter that matches nothing: exit 2" || bad "keys nosuchkey"
"$exe" keys --bogus >/dev/null 2>&1; [ $? -eq 2 ] && ok "crush keys --bogus: exit 2" || bad "keys --bogus"
for c in fields columns exit-codes; do
  "$exe" $c extra >/dev/null 2>&1; [ $? -eq 2 ] && ok "crush $c extra: exit 2" || bad "$c extra not refused"
done
"$exe" run "$src/inputs/verification/sod.yaml" --out "$work/t1" --threads 1 --quiet >/dev/null 2>&1 \
  && grep -q '"threads": 1,' "$work/t1/summary.json" && ok "--threads 1: the run's summary says 1 thread" || bad "--threads 1"
"$exe" run "$src/inputs/verification/sod.yaml" --out "$work/t0" --threads 0 --quiet >/dev/null 2>&1; rc=$?
[ $rc -eq 2 ] && [ ! -e "$work/t0" ] && ok "--threads 0: exit 2, nothing written" || bad "--threads 0: rc $rc"
exit $fail
