#!/usr/bin/env bash
# Failures are provoked and must stop the run with exit 3, a message naming the cause, cycle,
# time, zone, position and material, and a final dump (fields for ParaView, final_zones.csv).
set -uo pipefail
exe=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
fail=0
check() {  # name expected-cause deck --set ...
  local name=$1 cause=$2 deck=$3; shift 3
  "$exe" run "$src/inputs/verification/$deck" --out "$work/$name" --quiet "$@" > "$work/$name.out" 2> "$work/$name.err"
  local rc=$?
  local msg; msg=$(grep "run FAILED" "$work/$name.err")
  if [ $rc -ne 3 ]; then echo "FAIL $name: exit $rc, expected 3"; fail=1; return; fi
  grep -qF "$cause" <<< "$msg" || { echo "FAIL $name: cause '$cause' missing: $msg"; fail=1; return; }
  grep -qE "at cycle [0-9]+, t = " <<< "$msg" || { echo "FAIL $name: no cycle/time: $msg"; fail=1; return; }
  if [ "$name" != dt_floor ]; then
    grep -qE "zone [0-9]+ at \(.*\), region '.*', material '.*'" <<< "$msg" || { echo "FAIL $name: no zone/position/material: $msg"; fail=1; return; }
  fi
  [ -s "$work/$name/final_zones.csv" ] && [ -s "$work/$name/fields.xdmf" ] || { echo "FAIL $name: no final dump"; fail=1; return; }
  grep -q '"status": "failed"' "$work/$name/summary.json" || { echo "FAIL $name: summary not marked failed"; fail=1; return; }
  echo "ok   $name: $msg"
}
check dt_floor "time step collapsed" sod.yaml --set time.dt_min=1.0
check inverted_zone "non-positive volume" saltzman.yaml --set hydro.hourglass=0 --set hydro.q2=0 --set hydro.cfl=1.0 --set hydro.cflv=1.0
check eos_range "EOS evaluated outside its range" mg_piston_pmma.yaml --set boundaries.0.u=0.8 --set materials.pmma.eos.mie_gruneisen.s=3.4
check porous_solve "porous solve did not converge" mk_piston.yaml --set materials.sugar.porous.menikoff_kober.max_iterations=1 --set materials.sugar.porous.menikoff_kober.tolerance=1e-15
# NaN / Inf, injected (deck section `debug`) into a node velocity, a node position, a zone energy
# and a deviatoric stress: caught on the next cycle, named as NaN, with the zone (and node)
check nan_node_velocity "NaN or Inf" sod.yaml --set debug.inject_nan_cycle=20 --set debug.inject_nan_field=node_u --set debug.inject_nan_index=57
# the NaN spreads to the neighbours within the cycle that finds it: the report names a zone at a
# finite position next to the injected node, and the first node with a non-finite value
nan_named() {  # name
  grep -qE "zone [0-9]+ at \(-?[0-9][^n]*\), region" "$work/$1.err" || { echo "FAIL $1: no finite position named"; fail=1; }
  grep -qE "node [0-9]+ has a non-finite" "$work/$1.err" || { echo "FAIL $1: no node named"; fail=1; }
}
nan_named nan_node_velocity
check nan_node_position "NaN or Inf" saltzman.yaml --set debug.inject_nan_cycle=5 --set debug.inject_nan_field=node_x --set debug.inject_nan_index=100
grep -q "node 100 has a non-finite position" "$work/nan_node_position.err" || { echo "FAIL nan_node_position: node 100 not named"; fail=1; }
nan_named nan_node_position
check nan_energy "NaN or Inf" mk_piston.yaml --set debug.inject_nan_cycle=30 --set debug.inject_nan_field=zone_e --set debug.inject_nan_index=12
grep -q "zone 12 at" "$work/nan_energy.err" || { echo "FAIL nan_energy: zone 12 not named"; fail=1; }
check nan_stress "NaN or Inf" ep_piston.yaml --set debug.inject_nan_cycle=30 --set debug.inject_nan_field=zone_s_xx --set debug.inject_nan_index=7
nan_named nan_stress
exit $fail
