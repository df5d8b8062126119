#!/usr/bin/env bash
# Fuzz.CheckpointReaderReplay: the checkpoint fuzz target in the ordinary build (see
# tests/fuzz/fuzz_checkpoint.cpp): seeds written by this crush, tests/fuzz/ckpt_regressions/
# replayed, then 400 fixed pseudo-random inputs. Run from the repository root.
set -euo pipefail
crush=$1 replay=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
mkseed() {  # name deck --set...
  local name=$1 deck=$2; shift 2
  "$crush" run "$deck" --out "$work/$name" --quiet --set checkpoint.at_end=true "$@" >/dev/null
  ls "$work/$name"/checkpoints/ckpt_*.h5 | tail -1
}
list=$(mkseed grains inputs/verification/contact_grains.yaml --set time.end=0.3 --set "output.snapshot_times=[0.1, 0.2]")
list+=:$(mkseed mk inputs/verification/mk_piston.yaml --set mesh.blocks.stack.0.nx=60 --set time.end=0.5)
list+=:$(mkseed rz inputs/verification/sedov_spherical.yaml --set mesh.blocks.ny=12 --set mesh.blocks.stack.0.nx=12 --set time.end=0.05)
export CRUSH_FUZZ_CKPT=$list
regs=()
[ -d tests/fuzz/ckpt_regressions ] && for f in tests/fuzz/ckpt_regressions/*; do [ -f "$f" ] && regs+=("$f"); done
TMPDIR=$work "$replay" "${regs[@]}" --random 400 1 2>"$work/replay.err" | tee "$work/replay.out" || true
grep "outcomes" "$work/replay.err"
grep -q "none crashed" "$work/replay.out" || { echo "crashed on $work/last_random_input (add it to tests/fuzz/ckpt_regressions/)"; exit 1; }
