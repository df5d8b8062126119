#!/usr/bin/env bash
# A bad deck: exit 2, file:line:col and key in the message, no output directory; and an existing
# run directory survives a failed attempt untouched.
set -uo pipefail
exe=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
printf 'mesh:\n  blocks:\n    height: 1\n    stack:\n      - {name: a, region: g, length: 1, nx: 4}\nmaterials:\n  m: {eos: {ideal_gas: {gamma: 1.4}}}\nregions:\n  g: {material: m, rho: 1, p: 1}\ntime: {end: 0.1, dt_max: -1}\n' > "$work/bad.yaml"
"$exe" run "$work/bad.yaml" --out "$work/out" 2> "$work/err.txt"; rc=$?
cat "$work/err.txt"
[ $rc -eq 2 ] || { echo "expected exit 2, got $rc"; exit 1; }
grep -q "bad.yaml:10:.*key 'time.dt_max'" "$work/err.txt" || { echo "message lacks file:line and key"; exit 1; }
[ ! -e "$work/out" ] && [ ! -e "$work/out.partial" ] || { echo "something was written"; exit 1; }
# a good run, then a bad one into the same directory: the good one is still there, intact
sed 's/, dt_max: -1//' "$work/bad.yaml" > "$work/good.yaml"
"$exe" run "$work/good.yaml" --out "$work/out" --quiet >/dev/null || exit 1
sum=$(md5sum "$work/out/final_zones.csv")
"$exe" run "$work/bad.yaml" --out "$work/out" 2>/dev/null; [ $? -eq 2 ] || exit 1
[ "$(md5sum "$work/out/final_zones.csv")" = "$sum" ] || { echo "existing run was touched"; exit 1; }
echo "ok"
