#!/usr/bin/env bash
# crush sweep and crush calibrate hold --out to the folder rule (a marker, never a user's folder),
# and their concurrency is bounded:
#  1. a user's folder (a sweep_metrics.csv of their own) is refused, kept -- by --out and by a spec's out:
#  2. --jobs 0, --jobs 100000 and a spec's jobs: 0 are exit 2 naming them;
#  3. a rerun into crush's own sweep folder works; a calibrate --out that is a file is exit 2.
#   check_sweep_folder.sh CRUSH SOURCE_DIR SCRATCH
set -uo pipefail
exe=$1 src=$2 work=$3
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail=0
bad() { echo "FAIL $*"; fail=1; }
ok() { echo "ok   $*"; }
cat > s.yaml <<SPEC
base: $src/inputs/verification/sod.yaml
set: {time.end: 0.02}
sweeps:
  - {name: cfl, label: cfl, values: [0.3, 0.5], set: {hydro.cfl: "{v}"}}
SPEC
mkdir thesis; echo "3 months of work" > thesis/sweep_metrics.csv
"$exe" sweep s.yaml --out thesis >o1 2>e1; rc=$?
[ $rc -eq 2 ] && grep -q "3 months" thesis/sweep_metrics.csv && grep -q "not a folder crush wrote" e1 && ! grep -q Traceback e1 \
  && ok "a user's folder as --out: refused (exit 2), kept" || bad "user folder: rc $rc $(cat e1)"
sed "s|^base:|out: $work/thesis\nbase:|" s.yaml > s_out.yaml
"$exe" sweep s_out.yaml >o1b 2>e1b; rc=$?
[ $rc -eq 2 ] && grep -q "3 months" thesis/sweep_metrics.csv && ok "a spec's out: naming a user's folder: refused, kept" \
  || bad "spec out: rc $rc $(cat e1b)"
for j in 0 100000; do
  "$exe" sweep s.yaml --out j$j --jobs $j >/dev/null 2>e2; rc=$?
  [ $rc -eq 2 ] && grep -q "from 1 to 64" e2 && ! grep -q Traceback e2 && ok "--jobs $j: exit 2" || bad "--jobs $j: rc $rc $(cat e2)"
done
sed "s|^base:|jobs: 0\nbase:|" s.yaml > s_j0.yaml
"$exe" sweep s_j0.yaml --out jspec >/dev/null 2>e2b; rc=$?
[ $rc -eq 2 ] && grep -q "jobs" e2b && ! grep -q Traceback e2b && ok "a spec's jobs: 0: exit 2" || bad "spec jobs 0: rc $rc $(cat e2b)"
"$exe" sweep s.yaml --out own >/dev/null 2>&1 && "$exe" sweep s.yaml --out own >/dev/null 2>e3; rc=$?
[ $rc -eq 0 ] && [ -f own/.crush_sweep ] && [ -f own/sweep_metrics.csv ] && ok "a rerun into crush's own sweep folder" \
  || bad "own rerun: rc $rc $(cat e3)"
echo data > afile
"$exe" calibrate "$src/inputs/calibrate/sugar_continuum.yaml" --out afile >/dev/null 2>e4; rc=$?
[ $rc -eq 2 ] && grep -q data afile && ! grep -q Traceback e4 && ok "calibrate --out a file: exit 2, kept" \
  || bad "calibrate --out file: rc $rc $(cat e4)"
exit $fail
