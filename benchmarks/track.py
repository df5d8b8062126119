#!/usr/bin/python3
"""Store a benchmark result under benchmarks/results/ and compare it with the stored ones.

usage: track.py BENCH_T1.json BENCH_T2.json [--store] [--tolerance 0.10] [--flagged FILE] [--results DIR]
Each stored result is one JSON file named <date>_<commit>.json holding, per benchmark and thread
count, the rate (zone-cycles/s or zone-solves/s) and the machine class (cpu count, MHz, backend).
Prints, per benchmark, the speed-up over the previous stored result of the same machine class, and
exits 1 when a rate is more than `tolerance` below the best stored on that machine class.
--flagged FILE writes those benchmarks, one `name@threads` per line (empty file: none), so that
ci/bench.sh can run them again before it calls a drop a regression.
"""
import argparse
import datetime
import glob
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "results")


def rates(path):
    d = json.load(open(path))
    out = {}
    for b in d["benchmarks"]:
        name = b["name"].replace("/real_time", "")
        for key in ("zone_cycles_per_s", "zone_solves_per_s"):
            if key in b:
                out[name] = b[key]
    c = d["context"]
    machine = f"{c.get('num_cpus')}cpu-{int(c.get('mhz_per_cpu', 0))}MHz-{c.get('kokkos_backend', '?')}"
    return machine, out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("t1")
    ap.add_argument("t2")
    ap.add_argument("--store", action="store_true")
    ap.add_argument("--tolerance", type=float, default=0.10)
    ap.add_argument("--flagged", help="write the benchmarks below the tolerance here")
    ap.add_argument("--results", default=RESULTS, help="the stored results (default benchmarks/results)")
    a = ap.parse_args()
    machine, r1 = rates(a.t1)
    _, r2 = rates(a.t2)
    now = {"machine": machine, "date": f"{datetime.datetime.now():%Y-%m-%d %H:%M}",
           "commit": subprocess.run(["git", "-C", HERE, "describe", "--always", "--dirty"], capture_output=True,
                                    text=True).stdout.strip(),
           "rates": {f"{k}@1": v for k, v in r1.items()} | {f"{k}@2": v for k, v in r2.items()}}
    stored = []
    for f in sorted(glob.glob(os.path.join(a.results, "*.json"))):
        s = json.load(open(f))
        if s.get("machine") == machine:
            stored.append(s)
    worst = 0.0
    flagged = []
    print(f"machine class {machine}: {len(stored)} stored result(s)")
    for key, v in now["rates"].items():
        prev = stored[-1]["rates"].get(key) if stored else None
        best = max((s["rates"].get(key, 0.0) for s in stored), default=0.0)
        speed = f"{v / prev:5.2f}x vs previous" if prev else "   (first)"
        drop = 1 - v / best if best > 0 else 0.0
        worst = max(worst, drop)
        flag = "  REGRESSION" if drop > a.tolerance else ""
        if flag:
            flagged.append(key)
        print(f"  {key:45s} {v / 1e6:9.2f} M/s {speed}{flag}")
    if a.flagged:
        with open(a.flagged, "w") as f:
            f.writelines(k + "\n" for k in flagged)
    if a.store:
        os.makedirs(a.results, exist_ok=True)
        name = f"{datetime.datetime.now():%Y%m%d-%H%M}_{now['commit']}.json"
        json.dump(now, open(os.path.join(a.results, name), "w"), indent=1)
        print(f"stored {os.path.relpath(os.path.join(a.results, name))}")
    if worst > a.tolerance:
        print(f"a rate is {100 * worst:.0f}% below the best stored on this machine class (> {100 * a.tolerance:.0f}%)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
