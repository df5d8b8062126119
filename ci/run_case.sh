#!/usr/bin/env bash
# crush: install what is missing, build, run one shipped case and draw its pictures -- what
# ci/main.sh (the continuum case) and ci/meso.sh (the mesoscale case) share.
# usage: bash ci/run_case.sh DECK PLOTTER DEFAULT_OUT   (PLOTTER: a tool of tools/crush_tools, e.g. plot_run) [--out DIR] [--set key=value ...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
deck=$1 plotter=$2 out=$3; shift 3
bash ci/setup.sh openmp
cmake --preset openmp >/dev/null
cmake --build --preset openmp --target crush
export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
./build/openmp/crush run "$deck" --out "$out" "${args[@]}"
echo "crush: pictures:"
tools/crush-tool "$plotter" "$out" | sed 's/^/  /'
/usr/bin/python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
for g, m in s.get("gauge_metrics", {}).items():
    rms = m.get("pre_arrival_rms_m_per_s")
    print(f"crush: {g:17s} arrival {m['arrival_us']:.3f} us, plateau onset {m['onset_us']:.3f} us, "
          f"plateau {m['plateau_m_per_s']:.1f} m/s, early peak {m['peak_excess_m_per_s']:+.1f} m/s"
          + (f", pre-arrival rms {rms:.2f} m/s" if rms is not None else ""))
o = s.get("overlap", {})
if o:
    print(f"crush: largest overlap at any snapshot {o['max_depth_cm'] * 1e4:.3f} um "
          f"(tolerance {o['tolerance_cm'] * 1e4:.3f} um): {'ok' if o['within_tolerance'] else 'BEYOND TOLERANCE'}")
PY
