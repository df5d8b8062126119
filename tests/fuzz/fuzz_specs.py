#!/usr/bin/python3
"""The deck fuzzer's sibling for the Python commands' spec files: `crush sweep` and `crush
calibrate` specs, mutated with knowledge of their structure (a key dropped, duplicated or
renamed; a value swapped for another type, a huge, negative, non-finite or empty one; a list
emptied or grown; text cut short or given bytes that are not UTF-8), each run against a stand-in
crush that answers every `check` and `run` at once. The oracle: exit 0, 1, 2 or 3, one line on
error, never a traceback and never a hang (20 s each). Seeds: every shipped sweep and calibrate
spec. Prints the number of inputs tried; a failing input is kept in OUT/failures/.

usage: fuzz_specs.py SOURCE_DIR OUT [--seconds 60] [--seed 1]"""
import argparse
import copy
import glob
import os
import random
import shutil
import subprocess
import sys
import time

import yaml

FAKE_CRUSH = """#!/bin/sh
# a stand-in crush: `check` accepts every deck, `run` writes an empty run folder
if [ "$1" = run ]; then
  while [ $# -gt 0 ]; do
    if [ "$1" = --out ]; then
      mkdir -p "$2"
      echo '{"status": "completed", "gauge_metrics": {}}' > "$2/summary.json"
      printf 'time,input_u,input_v,transmitted_u,transmitted_v\n0,0,0,0,0\n1,0.01,0,0.01,0\n' > "$2/gauges.csv"
    fi
    shift
  done
fi
exit 0
"""

ODD = [None, True, 0, -1, 1e308, -1e308, float("nan"), float("inf"), "", "x" * 300, [], {}, [1, 2], {"a": 1},
       "{v}", "{v}/0", "9**9**9", "../../etc", 2 ** 70, 0.5, "1e-300", [[]], "\u00e9\u4e2d"]


def mutate(rng, node, depth=0):
    """A copy of node with one structural change somewhere in it."""
    if isinstance(node, dict) and node and (depth > 3 or rng.random() < 0.5):
        k = rng.choice(list(node))
        r = rng.random()
        n = dict(node)
        if r < 0.2:
            del n[k]
        elif r < 0.35:
            n[k + "_x"] = n[k]  # an unknown key
        elif r < 0.7:
            n[k] = copy.deepcopy(rng.choice(ODD))
        else:
            n[k] = mutate(rng, n[k], depth + 1)
        return n
    if isinstance(node, dict) and node:
        k = rng.choice(list(node))
        n = dict(node)
        n[k] = mutate(rng, n[k], depth + 1)
        return n
    if isinstance(node, list) and node:
        r = rng.random()
        n = list(node)
        i = rng.randrange(len(n))
        if r < 0.2:
            return []
        if r < 0.35:
            return n * rng.choice([2, 50])
        if r < 0.6:
            n[i] = copy.deepcopy(rng.choice(ODD))
            return n
        n[i] = mutate(rng, n[i], depth + 1)
        return n
    return copy.deepcopy(rng.choice(ODD))


def text_of(rng, data):
    try:
        t = yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    except Exception:  # noqa: BLE001  (a value PyYAML cannot write: the seed's text instead)
        t = "base: x\n"
    r = rng.random()
    if r < 0.08:
        t = t[: rng.randrange(max(1, len(t)))]  # cut short
    elif r < 0.14:
        lines = t.splitlines()
        if lines:
            i = rng.randrange(len(lines))
            lines.insert(i, lines[i])  # a key twice
        t = "\n".join(lines) + "\n"
    elif r < 0.18:
        return t.encode() + b"\xff\xfe"
    return t.encode()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("src")
    ap.add_argument("out")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(os.path.join(a.out, "failures"))
    fake = os.path.join(a.out, "crush")
    with open(fake, "w") as f:
        f.write(FAKE_CRUSH)
    os.chmod(fake, 0o755)
    seeds = []
    for tool, pat in (("sweep", "inputs/sweeps/*.yaml"), ("calibrate", "inputs/calibrate/*.yaml")):
        for p in sorted(glob.glob(os.path.join(a.src, pat))):
            d = yaml.safe_load(open(p))
            if isinstance(d.get("base"), str):  # absolute, so the spec may live anywhere
                d["base"] = os.path.normpath(os.path.join(os.path.dirname(p), d["base"]))
            seeds.append((tool, d))
    env = dict(os.environ, PYTHONPATH=os.path.join(a.src, "tools"))
    n = bad = 0
    codes = {}
    # the inputs that once failed, replayed first (their base decks under @SRC@)
    for f in sorted(glob.glob(os.path.join(a.src, "tests", "fuzz", "spec_regressions", "*.yaml"))):
        tool = os.path.basename(f).split("_")[0]
        spec = os.path.join(a.out, "regression.yaml")
        open(spec, "w").write(open(f).read().replace("@SRC@", a.src))
        p = subprocess.run([sys.executable, "-m", f"crush_tools.{tool}", "--crush", fake, spec, "--out",
                            os.path.join(a.out, "regression_run")], capture_output=True, text=True, env=env, timeout=20)
        if p.returncode not in (0, 1, 2, 3) or "Traceback" in p.stderr:
            bad += 1
            print(f"FAIL regression {f}: exit {p.returncode}\n{p.stderr.strip()[-300:]}", flush=True)
        shutil.rmtree(os.path.join(a.out, "regression_run"), ignore_errors=True)
    t_end = time.monotonic() + a.seconds
    while time.monotonic() < t_end:
        tool, seed = rng.choice(seeds)
        data = seed
        for _ in range(rng.choice([1, 1, 2, 3])):
            data = mutate(rng, data)
        spec = os.path.join(a.out, f"spec_{n % 4}.yaml")
        with open(spec, "wb") as f:
            f.write(text_of(rng, data))
        run = os.path.join(a.out, f"run_{n % 4}")
        shutil.rmtree(run, ignore_errors=True)
        cmd = [sys.executable, "-m", f"crush_tools.{tool}", "--crush", fake, spec, "--out", run]
        if tool == "calibrate":
            cmd.append("--no-plots")
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=20)
            rc, err = p.returncode, p.stderr
        except subprocess.TimeoutExpired:
            rc, err = "hang", "no answer in 20 s"
        n += 1
        codes[rc] = codes.get(rc, 0) + 1
        if rc not in (0, 1, 2, 3) or "Traceback" in err:
            bad += 1
            keep = os.path.join(a.out, "failures", f"{tool}_{n:05d}.yaml")
            shutil.copy(spec, keep)
            print(f"FAIL {tool} exit {rc}: {keep}\n{err.strip().splitlines()[-1] if err.strip() else ''}", flush=True)
    print(f"spec fuzz: {n} inputs in {a.seconds:g} s ({', '.join(f'exit {k}: {v}' for k, v in sorted(codes.items(), key=str))}), "
          f"{bad} failing")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
