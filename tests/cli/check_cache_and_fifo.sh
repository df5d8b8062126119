#!/usr/bin/env bash
# Files crush finds where it looks: a FIFO named like a checkpoint is never opened (a restart
# passes over it, a rerun into the folder is refused naming it; neither hangs); a packing cache
# whose packing.csv was edited or cut short is packed again (never used as it is); a cache folder
# that is a symbolic link is refused. Usage: check_cache_and_fifo.sh CRUSH SOURCE_DIR SCRATCH
set -u
exe=$1 src=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
"$exe" run "$src/inputs/verification/sod.yaml" --out I --quiet --set checkpoint.at_end=true >/dev/null 2>&1 || bad "the sod run failed"
mkfifo I/checkpoints/ckpt_000009999.h5
timeout 20 "$exe" run --restart I --out I2 --quiet --set time.end=0.3 > r1.out 2>&1; rc=$?
[ $rc = 0 ] && ok "a restart passes over a FIFO named like a checkpoint" || bad "restart beside a FIFO: exit $rc $(tail -2 r1.out)"
timeout 20 "$exe" run "$src/inputs/verification/sod.yaml" --out I --quiet > r2.out 2>&1; rc=$?
[ $rc = 2 ] && grep -q "not a regular file" r2.out && ok "a rerun into the folder: refused, naming the FIFO" \
  || bad "rerun beside a FIFO: exit $rc $(tail -2 r2.out)"
# the packing cache: a small bed (a few grains) packs in a second
cp "$src/inputs/sugar_mesoscale.yaml" m.yaml
small=(--set mesh.layers.width=0.05 --set mesh.layers.stack.sugar.packing.length=0.05
       --set mesh.layers.stack.sugar.packing.porosity=0.45
       --set "histories.p_line.line.from=[1.9, 0.02]" --set "histories.p_line.line.to=[2.5, 0.02]")
"$exe" check m.yaml "${small[@]}" > c1.out 2>&1 || bad "check of the small bed failed: $(tail -2 c1.out)"
zones=$(grep -o "ok ([0-9]* zones" c1.out)
csv=$(ls .crush_cache/packing_*/packing.csv)
head -4 "$csv" > t && mv t "$csv"
"$exe" check m.yaml "${small[@]}" > c2.out 2>&1 || bad "check after the cut failed: $(tail -2 c2.out)"
grep -q "does not match its checksum" c2.out && [ "$(grep -o "ok ([0-9]* zones" c2.out)" = "$zones" ] \
  && ok "a cut cached packing is packed again ($zones)" || bad "a cut cached packing was used: $(tail -2 c2.out)"
rm -rf .crush_cache && mkdir elsewhere && ln -s elsewhere .crush_cache
"$exe" check m.yaml "${small[@]}" > c3.out 2>&1; rc=$?
[ $rc = 2 ] && grep -q "symbolic link" c3.out && [ -z "$(ls elsewhere)" ] && ok "a symlinked cache folder: refused, nothing written through it" \
  || bad "symlinked cache: exit $rc $(tail -2 c3.out)"
[ $fail = 0 ] && echo "cache and fifo ok"
exit $fail
