#!/usr/bin/python3
"""Print one table from crush_bench JSON on 1 and 2 threads: zone-cycles/s, ns per zone-cycle,
2-thread speed-up, the fraction of the cycle's bandwidth floor, and the STREAM triad bandwidth
measured in the same run."""
import json
import sys


def load(path):
    d = json.load(open(path))
    rows = {}
    for b in d["benchmarks"]:
        rows[b["name"].replace("/real_time", "")] = b
    return d["context"], rows


# Bytes a cycle must move per zone (fields read + written per phase; docs/performance.md has the
# table). The floor is the 2-thread STREAM triad bandwidth of the same run divided by these.
CYCLE_BYTES = {
    "BM_Cycle_Sedov": 652,          # ideal gas, tensor Q, sub-zonal pressures
    "BM_Cycle_PorousStrip": 652,    # MG + MK: same fields (chi is read and written in every cycle)
    "BM_Cycle_StrengthStrip": 764,  # + s_xx s_yy s_xy eps_p (read twice, written once), w_p
    "BM_Cycle_SugarStrip": 764,     # MG + MK + J2 with Y(P)
}


def cycle_bytes(name):
    for k, v in CYCLE_BYTES.items():
        if name.startswith(k):
            return v
    return None


def main(p1, p2):
    c1, r1 = load(p1)
    c2, r2 = load(p2)
    print(f"machine: {c1.get('host_name', '?')}, {c1.get('num_cpus', '?')} cpus, backend {c1.get('kokkos_backend', '?')}")
    stream2 = next((b["bytes_per_s"] for n, b in r2.items() if n.startswith("BM_StreamTriad")), None)
    print(f"{'benchmark':40s} {'zones':>9s} {'Mzc/s 1t':>9s} {'Mzc/s 2t':>9s} {'ns/zc 2t':>9s} {'2t/1t':>6s}"
          f" {'floor 2t':>9s} {'of floor':>8s}")
    for name, b1 in r1.items():
        b2 = r2.get(name)
        if "zone_cycles_per_s" not in b1 or b2 is None:
            continue
        z1, z2 = b1["zone_cycles_per_s"], b2["zone_cycles_per_s"]
        zones = b1.get("zones", 0)
        nb = cycle_bytes(name)
        floor = f"{stream2 / nb / 1e6:7.1f} M {100 * z2 * nb / stream2:7.0f}%" if nb and stream2 else ""
        print(f"{name:40s} {zones:9.0f} {z1/1e6:9.2f} {z2/1e6:9.2f} {1e9/z2:9.1f} {z2/z1:6.2f} {floor}")
    for name, b1 in r1.items():
        b2 = r2.get(name)
        if b2 and "zone_solves_per_s" in b1:
            print(f"{name:40s} zone-solves/s: {b1['zone_solves_per_s']/1e6:.2f} M (1t), "
                  f"{b2['zone_solves_per_s']/1e6:.2f} M (2t); Newton iterations mean {b2['mean_iters']:.2f}, "
                  f"max {b2['max_iters']:.0f}")
        if b2 and name.startswith("BM_Case_"):
            print(f"{name:40s} wall time per run: {b1['real_time']:.2f} s (1t), {b2['real_time']:.2f} s (2t)")
    for name in r1:
        if name.startswith("BM_StreamTriad"):
            print(f"STREAM triad: {r1[name]['bytes_per_s']/1e9:.1f} GB/s (1 thread), "
                  f"{r2[name]['bytes_per_s']/1e9:.1f} GB/s (2 threads)")
    pack = {n.split("/")[0][len("BM_Machine_Pack"):]: b["pack_ops_per_s"] for n, b in r1.items()
            if n.startswith("BM_Machine_Pack") and "pack_ops_per_s" in b}
    if pack:  # one core's arithmetic: the compute floor (docs/performance.md)
        print("one core, packs of %d doubles: " % int(next(b["lanes"] for n, b in r1.items() if n.startswith("BM_Machine")))
              + ", ".join(f"{k} {v/1e9:.2f} G/s" for k, v in pack.items()))


if __name__ == "__main__":
    main(*sys.argv[1:3])
