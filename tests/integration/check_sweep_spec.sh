#!/usr/bin/env bash
# Reliability II: a sweep spec's arithmetic is bounded and its mistakes are exit-2
# messages naming the key, never a hang or a Python traceback; nothing is run.
#   check_sweep_spec.sh CRUSH SOURCE_DIR SCRATCH
set -uo pipefail
exe=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail=0 n=0
case_() {  # expected-text sweep-body
  n=$((n + 1))
  printf "base: %s\nsweeps:\n  - name: x\n    %b\n" "$src/inputs/verification/sod.yaml" "$2" > "s$n.yaml"
  out=$(timeout 20 "$exe" sweep "s$n.yaml" --out "out$n" 2>&1); rc=$?
  if [ $rc != 2 ] || ! grep -q -- "$1" <<< "$out" || grep -q Traceback <<< "$out" || [ -d "out$n/runs" ]; then
    echo "FAIL case $n (exit $rc; want 2 and '$1'): $out" | head -4; fail=1
  else
    echo "ok   $(tail -1 <<< "$out")"
  fi
}
case_ "out of bounds" 'values: [1, 2]\n    set: {hydro.cfl: "9**9**9**9"}'
case_ "at value 0: division by zero" 'values: [1, 0]\n    set: {hydro.cfl: "1/{v}"}'
case_ "values: a non-empty list" 'values: []\n    set: {hydro.cfl: "{v}"}'
case_ "a range needs 2 to 10000 points" 'range: {from: 0, to: 1, count: 1}\n    set: {hydro.cfl: "{v}"}'
case_ "a log range needs positive from and to" 'range: {from: 0, to: 1, count: 3, log: true}\n    set: {hydro.cfl: "{v}"}'
case_ "every value must be a number" 'values: [a, b]\n    set: {hydro.cfl: "{v}"}'
case_ "log10(): math domain error" 'values: [-1, 1]\n    set: {hydro.cfl: "log10({v})"}'
# a sweep's name names files and directories under --out: a path is refused, nothing written outside
spec_name() {  # expected-text name
  n=$((n + 1))
  printf "base: %s\nsweeps:\n  - name: %s\n    values: [0.5]\n    set: {hydro.cfl: \"{v}\"}\n" "$src/inputs/verification/sod.yaml" "$2" > "s$n.yaml"
  mkdir -p "deep$n/in"
  out=$(cd "deep$n/in" && timeout 20 "$exe" sweep "../../s$n.yaml" --out out 2>&1); rc=$?
  if [ $rc != 2 ] || ! grep -q -- "$1" <<< "$out" || grep -q Traceback <<< "$out"; then
    echo "FAIL case $n (exit $rc; want 2 and '$1'): $out" | head -4; fail=1
  elif [ "$(ls -A "deep$n")" != "in" ] || [ -n "$(ls -A "deep$n/in")" ] || ls /tmp/evil* >/dev/null 2>&1; then
    echo "FAIL case $n: something was written: $(ls -A "deep$n/in")"; fail=1
  else
    echo "ok   $(tail -1 <<< "$out")"
  fi
}
spec_name "is not a plain name" "../evil"
spec_name "is not a plain name" "/tmp/evil"
spec_name "is not a plain name" "'a,b'"
[ $fail = 0 ] && echo "PASS: sweep spec errors"
exit $fail
