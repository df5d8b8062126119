#!/usr/bin/env bash
# Inputs that used to be taken wrongly without a word:
#  1. a packing_file without its header keeps its first grain (line 1 used to be skipped whatever it held);
#  2. a pack spec's seed or max_steps that is not a whole number is refused (1.9 used to pack as 1);
#  3. a restart whose time.end is before the checkpoint's time is refused (it used to "complete");
#  4. crush extract with an ensemble run that does not exist is refused (it used to be skipped);
#  5. resources bounded before anything is allocated: a grain below 1 um (Box2D aborted), a grain
#     that would rain millions of bodies, a placements_file that is /dev/zero, 10^4+ gauges;
#  6. a grain placed twice (every node on the other's nodes and edges, none inside) is refused;
#  7. a packing_file grain outside its box, or of side 0, is refused naming it;
#  8. a restart from another folder finds the deck's relative packing_file where the deck is;
#  9. the memory budget counts the whole mesh (every assembly copy, every layer) before allocating it;
# 10. a run whose own overlap check fails says so on stderr and exits 3 (its outputs kept);
# 11. a pack spec with a key twice is refused at the second (yaml-cpp kept the first).
#   check_input_refusals.sh CRUSH SOURCE_DIR SCRATCH
set -uo pipefail
exe=$1 src=$2 work=$3
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
# 1
sed 's/meso_grains_into_face.csv/with_header.csv/' "$src/tests/data/bad_decks/meso_packing_overlaps_face.yaml" | grep -v '^# expect' > h.yaml
sed 's/with_header.csv/no_header.csv/' h.yaml > n.yaml
cp "$src/tests/data/bad_decks/meso_grains.csv" with_header.csv
tail -n +2 with_header.csv > no_header.csv
zh=$("$exe" check h.yaml 2>&1 | sed -n 's/.*ok (\([0-9]*\) zones.*/\1/p'); zn=$("$exe" check n.yaml 2>&1 | sed -n 's/.*ok (\([0-9]*\) zones.*/\1/p')
[ -n "$zh" ] && [ "$zh" = "$zn" ] && ok "a packing_file with and without its header: the same $zh zones" \
  || bad "header: $zh zones with it, $zn without"
# 2
for k in "seed: 1.9" "max_steps: 0.5"; do
  printf 'length: 0.06\nwidth: 0.06\ngrain: 0.012\nporosity: 0.4\n%s\n' "$k" > spec.yaml
  "$exe" pack spec.yaml --out p >/dev/null 2>e2; rc=$?
  [ $rc -eq 2 ] && grep -q "is not an integer" e2 && [ ! -e p ] && ok "pack spec '$k': exit 2, nothing written" \
    || bad "pack spec '$k': rc $rc $(cat e2)"
done
# 3
"$exe" run "$src/inputs/verification/sod.yaml" --out r --quiet --set checkpoint.every_cycles=80 >/dev/null 2>&1 || bad "sod run"
"$exe" run --restart r/checkpoints/ckpt_000000160.h5 --out r2 --set time.end=0.05 --quiet >/dev/null 2>e3; rc=$?
[ $rc -eq 2 ] && grep -q "is before the checkpoint's t" e3 && [ ! -e r2 ] && ok "a restart with time.end before the checkpoint: exit 2" \
  || bad "restart before: rc $rc $(cat e3)"
"$exe" run --restart r/checkpoints/ckpt_000000160.h5 --out r3 --set time.end=0.25 --quiet >/dev/null 2>&1 \
  && ok "a restart with a later time.end still runs" || bad "restart later"
# 4
"$exe" extract r --ensemble r no_such_1 --out ex >/dev/null 2>e4; rc=$?
[ $rc -eq 2 ] && grep -q "no_such_1" e4 && ! grep -q Traceback e4 && ok "extract with a missing ensemble run: exit 2 naming it" \
  || bad "extract ensemble: rc $rc $(cat e4)"
# 5
for g in 1.0e-30 2.0e-4; do
  printf 'length: 0.4\nwidth: 0.24\ngrain: %s\nporosity: 0.27\n' "$g" > g.yaml
  timeout 30 "$exe" pack g.yaml --out pg >/dev/null 2>e5; rc=$?
  [ $rc -eq 2 ] && grep -q "grain" e5 && [ ! -e pg ] && ok "pack grain $g: exit 2 ($(tail -1 e5 | cut -c1-110))" \
    || bad "pack grain $g: rc $rc $(tail -2 e5)"
done
sed "s|placements_file: contact_grains.csv|placements_file: /dev/zero|" "$src/inputs/verification/contact_grains.yaml" > dz.yaml
timeout 30 "$exe" check dz.yaml >/dev/null 2>e6; rc=$?
[ $rc -eq 2 ] && grep -q "not a regular file" e6 && ok "placements_file /dev/zero: exit 2 at once" || bad "placements /dev/zero: rc $rc $(tail -2 e6)"
{ grep -v "^gauges:\|^  - {name: \(contact\|shock\)," "$src/inputs/verification/sod.yaml"
  echo "gauges:"; for i in $(seq 0 10000); do echo "  - {name: g$i, x: 0.5, y: 0.05}"; done; } > many.yaml
timeout 60 "$exe" check many.yaml >/dev/null 2>e7; rc=$?
[ $rc -eq 2 ] && grep -q "10001 gauges" e7 && ok "10001 gauges: exit 2 before any is placed" || bad "many gauges: rc $rc $(tail -2 e7)"
# 6
mkdir -p dup && cp "$src/inputs/verification/contact_grains.yaml" dup/
(cat "$src/inputs/verification/contact_grains.csv"; sed -n 3p "$src/inputs/verification/contact_grains.csv") > dup/contact_grains.csv
"$exe" check dup/contact_grains.yaml >/dev/null 2>e8; rc=$?
[ $rc -eq 2 ] && grep -q "zone centres inside another body" e8 && ok "a grain placed twice: exit 2 ($(tail -1 e8 | cut -c1-90))" \
  || bad "a grain placed twice: rc $rc $(tail -1 e8)"
# 7
awk -F, 'NR == 3 {$3 = "0.5"} {print}' OFS=, with_header.csv > far.csv
sed 's/with_header.csv/far.csv/' h.yaml > far.yaml
"$exe" check far.yaml >/dev/null 2>e9; rc=$?
[ $rc -eq 2 ] && grep -q "outside its box" e9 && ok "a packing grain outside its box: exit 2" || bad "grain outside its box: rc $rc $(tail -1 e9)"
awk -F, 'NR == 3 {$5 = "0"} {print}' OFS=, with_header.csv > zero.csv
sed 's/with_header.csv/zero.csv/' h.yaml > zero.yaml
"$exe" check zero.yaml >/dev/null 2>e10; rc=$?
[ $rc -eq 2 ] && grep -q "side must be positive" e10 && ok "a packing grain of side 0: exit 2, said so" || bad "side 0: rc $rc $(tail -1 e10)"
# 8
"$exe" run h.yaml --out rel --quiet --set time.end=0.05 --set checkpoint.at_end=true >/dev/null 2>e11 || bad "rel run: $(tail -1 e11)"
mkdir -p elsewhere && (cd elsewhere && "$exe" run --restart ../rel --out ../rel2 --quiet --set time.end=0.1 >/dev/null 2>../e12); rc=$?
[ $rc -eq 0 ] && ok "a restart from another folder finds the deck's packing_file" || bad "restart from elsewhere: rc $rc $(tail -1 e12)"
# 9
mkdir -p copies && cp "$src/inputs/verification/contact_grains.yaml" copies/
for i in $(seq 0 19999); do echo "$(( i % 200 )).5e-1, $(( 10 + i / 200 )).5e-1"; done > copies/contact_grains.csv
CRUSH_MAX_MEMORY_GB=0.05 timeout 60 "$exe" check copies/contact_grains.yaml >/dev/null 2>e13; rc=$?
[ $rc -eq 2 ] && grep -q "placements.*3.2e+05 zones" e13 && ok "20,000 copies of a grain over the cap: exit 2 before assembly" \
  || bad "assembly copies: rc $rc $(tail -1 e13)"
CRUSH_MAX_MEMORY_GB=0.1 timeout 60 "$exe" check "$src/inputs/sugar_mesoscale.yaml" --set mesh.layers.stack.0.zone=5e-5 >/dev/null 2>e14; rc=$?
[ $rc -eq 2 ] && grep -q "stack\[0\].zone.*CRUSH_MAX_MEMORY_GB" e14 && ok "a layer's zones over the cap: exit 2" || bad "layer cap: rc $rc $(tail -1 e14)"
timeout 60 "$exe" check "$src/inputs/sugar_mesoscale.yaml" --set mesh.layers.stack.0.zone=1e-7 >/dev/null 2>e15; rc=$?
[ $rc -eq 2 ] && grep -q "zones need" e15 && ok "a layer of 3.6e13 zones: exit 2, nothing allocated" || bad "layer huge: rc $rc $(tail -1 e15)"
# 10
"$exe" run "$src/inputs/verification/contact_grains.yaml" --out ov --quiet --set time.end=2.0 --set 'output.snapshot_times=[2.0]' \
  --set 'contact.pairs=[{a: grain, b: grain}, {a: grain, b: wall}, {a: grain, b: floor}, {a: grain, b: lid}]' >/dev/null 2>e16; rc=$?
[ $rc -eq 3 ] && grep -q "FAILED its overlap check" e16 && [ -f ov/summary.json ] && ok "a run through its own overlap check: exit 3, said, kept" \
  || bad "overlap check: rc $rc $(tail -1 e16)"
# 11
printf 'length: 0.06\nwidth: 0.06\ngrain: 0.012\nporosity: 0.4\nporosity: 0.5\n' > dupspec.yaml
"$exe" pack dupspec.yaml --out pd >/dev/null 2>e17; rc=$?
[ $rc -eq 2 ] && grep -q "dupspec.yaml:5:1: key 'porosity': duplicate key" e17 && [ ! -e pd ] && ok "a pack spec key twice: exit 2 at file:line" \
  || bad "pack spec duplicate: rc $rc $(tail -1 e17)"
exit $fail
