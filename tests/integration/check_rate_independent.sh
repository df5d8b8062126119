#!/usr/bin/env bash
# relaxation_time = 0 gives the rate-independent model's results bit for bit: every
# shipped deck with a porous material is run with the key set to 0 explicitly, and the SHA-256 of
# its gauges.csv, dt_history.csv and final_zones.csv (the columns that existed before relaxation,
# i.e. without chi_lag) must equal those recorded in tests/data/reference/rate_independent.sha256 by
# the build before relaxation existed (commit 42888da, same machine class).
# A machine of another class (the CPU line recorded in the reference differs) may round glibc's
# log differently: there a mismatch is reported and the test skipped (exit 77), never passed.
# Usage: check_rate_independent.sh CRUSH SOURCE_DIR SCRATCH [--record]
set -u
crush=$1 src=$2 scratch=$3 record=${4:-}
ref=$src/tests/data/reference/rate_independent.sha256
export OMP_NUM_THREADS=2 OMP_PROC_BIND=false
cpu=$(grep -m1 "model name" /proc/cpuinfo | sed 's/.*: //')
decks="sugar_continuum.yaml:sugar.porous.menikoff_kober sugar_continuum_classic.yaml:sugar.porous.p_alpha
verification/mk_piston.yaml:sugar.porous.menikoff_kober verification/palpha_piston.yaml:sugar.porous.p_alpha"
rm -rf "$scratch" && mkdir -p "$scratch"
out=$scratch/hashes
: > "$out"
for d in $decks; do
  deck=${d%%:*} key=${d#*:}
  name=$(basename "$deck" .yaml)
  set_key=(--set "materials.$key.relaxation_time=0")
  [ "$record" = "--record" ] && set_key=()  # (recorded with the build before the key existed)
  if ! "$crush" run "$src/inputs/$deck" --out "$scratch/$name" "${set_key[@]}" > "$scratch/$name.log" 2>&1; then
    echo "FAIL: $deck with relaxation_time=0 did not run:"; tail -5 "$scratch/$name.log"; exit 1
  fi
  g=$(sha256sum < "$scratch/$name/gauges.csv" | cut -c1-64)
  t=$(sha256sum < "$scratch/$name/dt_history.csv" | cut -c1-64)
  z=$(cut -d, -f1-19 "$scratch/$name/final_zones.csv" | sha256sum | cut -c1-64)
  echo "$name gauges $g" >> "$out"
  echo "$name dt_history $t" >> "$out"
  echo "$name final_zones $z" >> "$out"
done
if [ "$record" = "--record" ]; then
  { echo "# cpu: $cpu"; cat "$out"; } > "$ref"
  echo "recorded $ref"; exit 0
fi
ref_cpu=$(sed -n 's/^# cpu: //p' "$ref")
if diff <(grep -v '^#' "$ref") "$out" > "$scratch/diff"; then
  echo "PASS: relaxation_time = 0 is bit for bit the rate-independent model on $(wc -l < "$out") files"
  exit 0
fi
echo "mismatch against $ref:"; cat "$scratch/diff"
if [ "$cpu" != "$ref_cpu" ]; then
  echo "SKIP: this CPU ($cpu) is not the reference's ($ref_cpu); its libm may round differently"
  exit 77
fi
echo "FAIL: relaxation_time = 0 changed results"
exit 1
