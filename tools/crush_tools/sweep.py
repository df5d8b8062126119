#!/usr/bin/env python3
"""crush sweep: run a base deck over values of deck keys, two runs at a time.

usage: crush sweep SPEC [--jobs N] [--out DIR] [--scheduler local|slurm [--partition P] [--account A]
                        [--time-limit T] [--retries N]]      (or: sweep.py --crush EXE SPEC ...)

SPEC (YAML):
  base: ../sugar_continuum.yaml      # relative to the spec file
  jobs: 2                            # runs at a time (default 2: this machine's cores)
  out: runs/sweeps/NAME              # default runs/sweeps/<spec file name>
  sweeps:                            # each swept on its own around the base deck (or: cases, below)
    - name: shear_modulus
      label: "G (Mbar)"              # legend / table heading
      values: [0.025, 0.05, 0.1, 0.2]          # or  range: {from: a, to: b, count: n, log: false}
      set: {materials.sugar.strength.shear_modulus: "{v}"}   # arithmetic of {v}: + - * / ** int() round()
    - name: hardening                # named cases: deck keys set verbatim (any YAML value)
      cases:
        - {label: "Fit 1", set: {materials.m.strength.yield: "{linear_hardening: {Y0: 0.004, H: 0.005}}"}}
  set: {output.snapshot_times: "[12.0]"}     # optional: deck keys set verbatim on every run
  ensemble:                          # optional: every point over an ensemble of packings (one is one sample)
    key: mesh.layers.stack.sugar.packing.seed
    seeds: [1, 2, 3]                 # or count: N (seeds 1..N)
  gauges: [transmitted_line]         # optional: the gauges of the band plots (default input, transmitted)
  accept_failed_after: 9.5           # optional (us): a run that fails (exit 3) after this time still gives
                                     # its metrics (they need only the record before it); its row says so
  scheduler:                         # optional: where the runs run (the --scheduler flags win)
    type: slurm                      # local (default: `jobs` at a time here) | slurm (an sbatch job array)
    partition: batch                 # slurm: --partition, --account, --time of every task
    account: myproject
    time: "00:30:00"
    sbatch: ["--qos=normal"]         # slurm: further #SBATCH lines
    retries: 2                       # slurm: a task Slurm ended (scancel, a time limit) is submitted again
Rerun with the same --out to go on: a run that finished with the same command is never redone
(OUT/runs_done.json); a second sweep into an OUT another one is writing is refused (OUT/.crush_lock).
Writes OUT/sweep_metrics.csv (one row of metrics per run; a failed run is a row with its error; its
run_dir relative to OUT; the same bytes whichever scheduler ran them), OUT/sweep_timings.csv (each run's wall seconds),
OUT/<name>_overlay.png (the gauge histories of every run of that sweep) and, with an ensemble,
OUT/sweep_summary.csv (per point: runs ok, mean, std, min, max of every metric) and
OUT/<name>_bands.png (per point the ensemble's mean gauge history with a +-1 sigma band), and
OUT/<name>_metrics.png: each onset and plateau against the swept value (the paper's sensitivity
figures), with the ensemble's +-1 sigma as error bars where there is one.
Before any run, `crush check` takes the first point of every sweep: a misspelt key stops the sweep
(exit 2) instead of failing every run. Ctrl-C (or SIGTERM) ends the runs still going, writes
sweep_metrics.csv with what finished, and exits 130.
"""
import argparse
import ast
import concurrent.futures as cf
import csv
import json
import math
import operator
import os
import re
import subprocess
import sys

import yaml

if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools import plot_run, runner, scheduler  # noqa: E402
from crush_tools.common import bounded_jobs, claim_folder, free_cores, load_spec_yaml  # noqa: E402

_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
        ast.Pow: operator.pow, ast.USub: operator.neg, ast.UAdd: operator.pos}
_FUNCS = {"int": int, "round": round, "float": float, "sqrt": math.sqrt, "log10": math.log10}


def evaluate(expr, v):
    """Safe arithmetic on the swept value v (no names but v and a few functions)."""
    def ev(n):
        if isinstance(n, ast.Expression):
            return ev(n.body)
        if isinstance(n, ast.Constant) and isinstance(n.value, (int, float)):
            return n.value
        if isinstance(n, ast.Name) and n.id == "v":
            return v
        if isinstance(n, ast.BinOp) and type(n.op) in _OPS:
            # bounded arithmetic: floats only (no unbounded integers: 9**9**9**9 must not hang)
            a, b = float(ev(n.left)), float(ev(n.right))
            if isinstance(n.op, ast.Pow) and (abs(b) > 1000 or (a == 0 and b < 0)):
                raise ValueError(f"power {a:g} ** {b:g} is out of bounds (exponent at most 1000 in size)")
            try:
                r = _OPS[type(n.op)](a, b)
            except ZeroDivisionError:
                raise ValueError("division by zero")
            except OverflowError:
                raise ValueError("the value overflows")
            if isinstance(r, complex) or not math.isfinite(r):
                raise ValueError(f"the value is not a finite real number ({r})")
            return r
        if isinstance(n, ast.UnaryOp) and type(n.op) in _OPS:
            return _OPS[type(n.op)](ev(n.operand))
        if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id in _FUNCS and len(n.args) == 1:
            try:
                return _FUNCS[n.func.id](ev(n.args[0]))
            except (ValueError, OverflowError) as e:
                raise ValueError(f"{n.func.id}(): {e}")
        raise ValueError(f"not allowed in a sweep expression: {ast.dump(n)}")
    return ev(ast.parse(str(expr).replace("{v}", "v"), mode="eval"))


def fail(spec, msg):
    print(f"crush sweep: error: {spec}: {msg}", file=sys.stderr)
    sys.exit(2)


PLAIN_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_-]{0,63}")


def load_spec(path):
    spec = load_spec_yaml("crush sweep", path)
    if not isinstance(spec, dict):
        fail(path, "must be a map with keys base, sweeps (and optionally jobs, out)")
    unknown = set(spec) - {"base", "jobs", "out", "sweeps", "title", "set", "ensemble", "gauges", "accept_failed_after",
                         "scheduler"}
    if unknown:
        fail(path, f"unknown key(s): {', '.join(sorted(unknown))}")
    if "base" not in spec or "sweeps" not in spec:
        fail(path, "needs 'base' (the deck) and 'sweeps'")
    if not isinstance(spec["base"], str) or not spec["base"]:
        fail(path, f"base: {spec['base']!r} is not a deck's path")
    if not isinstance(spec["sweeps"], list) or not spec["sweeps"]:
        fail(path, "sweeps: a non-empty list of sweeps")
    g = spec.get("gauges")
    if g is not None and (not isinstance(g, list) or not g or not all(isinstance(x, str) and x for x in g)):
        fail(path, f"gauges: a list of gauge names (got {g!r})")
    late = spec.get("accept_failed_after")
    if late is not None and (isinstance(late, bool) or not isinstance(late, (int, float)) or not math.isfinite(late)
                             or late < 0):
        fail(path, f"accept_failed_after: {late!r} is not a time in us")
    st = spec.get("set")
    if st is not None and (not isinstance(st, dict) or not all(isinstance(k, str) and isinstance(v, (str, int, float, bool))
                                                                 for k, v in st.items())):
        fail(path, "set: a map of deck keys to values")
    for k in ("out", "title"):
        if spec.get(k) is not None and not isinstance(spec[k], str):
            fail(path, f"{k}: {spec[k]!r} is not text")
    base = os.path.normpath(os.path.join(os.path.dirname(path), spec["base"]))
    if not os.path.exists(base):
        fail(path, f"base deck {base} does not exist")
    sweeps = []
    names = set()
    for i, s in enumerate(spec["sweeps"]):
        where = f"sweeps[{i}]"
        # a sweep's name is a file and directory name under --out: a plain identifier, never a path
        if isinstance(s, dict) and "name" in s:
            nm = s["name"]
            if not isinstance(nm, str) or not PLAIN_NAME.fullmatch(nm):
                fail(path, f"{where}.name: {nm!r} is not a plain name (letters, digits, '_' and '-', starting "
                           "with a letter or '_', at most 64): it names files and directories under --out")
            if nm in names:
                fail(path, f"{where}.name: duplicate sweep name {nm!r}")
            names.add(nm)
        if isinstance(s, dict) and "cases" in s and "name" not in s:
            fail(path, f"{where}: a cases sweep needs a name (it names the sweep's files)")
        if isinstance(s, dict) and "cases" in s:  # named cases, each a map of deck keys set verbatim
            bad = set(s) - {"name", "label", "cases"}
            if bad:
                fail(path, f"{where}: unknown key(s): {', '.join(sorted(bad))}")
            cases = s["cases"]
            if not isinstance(cases, list) or not cases or not all(
                    isinstance(c, dict) and set(c) <= {"label", "set"} and isinstance(c.get("set"), dict) for c in cases):
                fail(path, f"{where}.cases: a list of {{label, set: {{deck key: value}}}}")
            sweeps.append(dict(name=s["name"], label=s.get("label", s["name"]), values=list(range(len(cases))),
                               set={}, cases=[{k: str(v) for k, v in c["set"].items()} for c in cases],
                               labels=[c.get("label", f"case {i}") for i, c in enumerate(cases)]))
            continue
        if not isinstance(s, dict) or "name" not in s or "set" not in s:
            fail(path, f"{where}: needs name, set and values (or range), or cases")
        bad = set(s) - {"name", "label", "values", "range", "set", "labels"}
        if bad:
            fail(path, f"{where}: unknown key(s): {', '.join(sorted(bad))}")
        if "values" in s:
            if not isinstance(s["values"], list) or not s["values"]:
                fail(path, f"{where}.values: a non-empty list of numbers")
            try:
                vals = [float(x) for x in s["values"]]
            except (TypeError, ValueError):
                fail(path, f"{where}.values: every value must be a number (got {s['values']!r})")
        elif "range" in s:
            r = s["range"]
            if not isinstance(r, dict) or not {"from", "to", "count"} <= set(r):
                fail(path, f"{where}.range: needs from, to and count")
            try:
                n = int(r["count"])
                lo_, hi_ = float(r["from"]), float(r["to"])
            except (TypeError, ValueError):
                fail(path, f"{where}.range: from, to and count must be numbers")
            if n < 2 or n > 10000:
                fail(path, f"{where}.range.count: {n}: a range needs 2 to 10000 points (one point: use values)")
            if r.get("log") and (lo_ <= 0 or hi_ <= 0):
                fail(path, f"{where}.range: a log range needs positive from and to (got {lo_:g}, {hi_:g})")
            if r.get("log"):
                vals = [lo_ * (hi_ / lo_) ** (k / (n - 1)) for k in range(n)]
            else:
                vals = [lo_ + (hi_ - lo_) * k / (n - 1) for k in range(n)]
        else:
            fail(path, f"{where}: needs values or range")
        if not all(math.isfinite(v) for v in vals):
            fail(path, f"{where}: every value must be a finite number (got {vals!r})")
        if s.get("labels") is not None and (not isinstance(s["labels"], list) or len(s["labels"]) != len(vals)):
            fail(path, f"{where}.labels: one label per value ({len(vals)} values)")
        if not isinstance(s["set"], dict) or not s["set"]:
            fail(path, f"{where}.set: a map of deck keys to expressions of {{v}}")
        for key, expr in s["set"].items():
            if len(str(expr)) > 1000:
                fail(path, f"{where}.set.{key}: an expression of {len(str(expr))} characters (at most 1000)")
            for v in vals:  # every value: a division by zero at one of them is the spec's error too
                try:
                    evaluate(expr, v)
                except (ValueError, SyntaxError, TypeError, RecursionError, MemoryError) as e:
                    fail(path, f"{where}.set.{key}: at value {v:g}: {e}")
        sweeps.append(dict(name=s["name"], label=s.get("label", s["name"]), values=vals, set=s["set"],
                           labels=s.get("labels")))
    ens = spec.get("ensemble")
    if ens is not None:
        if not isinstance(ens, dict) or "key" not in ens or ("seeds" not in ens and "count" not in ens):
            fail(path, "ensemble: needs key and seeds (or count)")
        bad = set(ens) - {"key", "seeds", "count"}
        if bad:
            fail(path, f"ensemble: unknown key(s): {', '.join(sorted(bad))}")
        if not isinstance(ens["key"], str) or not ens["key"]:
            fail(path, f"ensemble.key: {ens['key']!r} is not a deck key")
        raw = ens.get("seeds")
        if "seeds" in ens and (not isinstance(raw, list) or not all(isinstance(x, int) and not isinstance(x, bool) for x in raw)):
            fail(path, f"ensemble.seeds: a list of whole numbers (got {raw!r})")
        if "count" in ens and (not isinstance(ens["count"], int) or isinstance(ens["count"], bool)
                               or not 1 <= ens["count"] <= 10000):
            fail(path, f"ensemble.count: {ens['count']!r}: a whole number from 1 to 10000")
        if "seeds" in ens and len(raw) > 10000:
            fail(path, f"ensemble.seeds: {len(raw)} seeds (at most 10000)")
        seeds = list(raw) if "seeds" in ens else list(range(1, ens["count"] + 1))
        if not seeds:
            fail(path, "ensemble: no seeds")
        spec["_seeds"] = seeds
    if "set" in spec and not isinstance(spec["set"], dict):
        fail(path, "set: must be a map of deck key: value")
    return spec, base, sweeps


GAUGE_METRICS = ("arrival_us", "onset_us", "plateau_m_per_s", "peak_excess_m_per_s", "pre_arrival_rms_m_per_s",
                 "rise_10_90_us")
METRIC_COLUMNS = ["input_arrival_us", "input_onset_us", "input_plateau_m_per_s", "input_peak_excess_m_per_s",
                  "transmitted_arrival_us", "transmitted_onset_us", "transmitted_plateau_m_per_s",
                  "transmitted_peak_excess_m_per_s", "transmitted_pre_arrival_rms_m_per_s",
                  "input_line_onset_us", "input_line_plateau_m_per_s", "transmitted_line_arrival_us",
                  "transmitted_line_onset_us", "transmitted_line_plateau_m_per_s",
                  "transmitted_line_pre_arrival_rms_m_per_s", "input_rise_10_90_us", "transmitted_rise_10_90_us",
                  "mean_final_porosity", "cycles"]


def run_threads(jobs):
    """OpenMP threads per run: the cores shared among the runs at a time (OMP_NUM_THREADS, if the user
    set it, wins). Every run taking every core oversubscribed the machine: two runs of 2 threads on
    2 cores spun in each other's barriers, ~6x slower (the mesoscale case at 2 x 2 zones per grain
    to 9.5 us: 214 s, and 32 s with 1 thread each)."""
    if os.environ.get("OMP_NUM_THREADS"):
        return None
    cores, free = free_cores()
    if free < cores:  # another process holds cores: a run's threads must not wait on it
        print(f"crush sweep: {cores - free} of {cores} cores busy with other processes: "
              f"{max(1, free // max(1, jobs))} thread(s) per run", flush=True)
    return max(1, free // max(1, jobs))


def metrics_row(outdir):
    row = {c: "" for c in METRIC_COLUMNS}
    try:
        s = json.load(open(os.path.join(outdir, "summary.json")))
    except OSError:
        return row
    for g, m in s.get("gauge_metrics", {}).items():
        for key in GAUGE_METRICS:
            if f"{g}_{key}" in row and m.get(key) is not None:
                row[f"{g}_{key}"] = m.get(key, "")
    por = s.get("porosity_profile", {})
    if por:
        row["mean_final_porosity"] = next(iter(por.values())).get("mean", "")
    elif s.get("specimen_porosity"):  # a grain bed: its porosity at the end (grain area / enclosed area)
        row["mean_final_porosity"] = next(iter(s["specimen_porosity"].values())).get("final", "")
    row["cycles"] = s.get("cycles", "")
    return row


def plot_metrics(out, s, tasks, gauges):
    """The paper's sensitivity figures: each gauge's onset and plateau against the swept value, the
    ensemble's mean with +-1 sigma error bars (n - 1) where a point has several packings."""
    import numpy as np
    import matplotlib.pyplot as plt
    panels = [(f"{g}_{m}", g, m) for m in ("onset_us", "plateau_m_per_s") for g in gauges]
    numeric = not s.get("cases")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    drew = False
    for k, (col, g, m) in enumerate(panels):
        ax = axes[0 if m == "onset_us" else 1]
        xs, ys, es, labels = [], [], [], []
        for i, v in enumerate(s["values"]):
            vals = [float(t["metrics"][col]) for t in tasks
                    if t["index"] == i and t.get("usable") and t["metrics"].get(col) not in ("", None)]
            if not vals:
                continue
            xs.append(v if numeric else i)
            ys.append(float(np.mean(vals)))
            es.append(float(np.std(vals, ddof=1)) if len(vals) > 1 else 0.0)
            labels.append(next(t["label"] for t in tasks if t["index"] == i))
        if not xs:
            continue
        ax.errorbar(xs, ys, yerr=es if any(es) else None, fmt="o-", capsize=3, color=f"C{k % len(gauges)}", label=g)
        if not numeric:
            ax.set_xticks(xs)
            ax.set_xticklabels(labels, rotation=20, fontsize=8)
        drew = True
    if not drew:
        plt.close(fig)
        return None
    for ax, what in zip(axes, ("plateau onset (us after impact)", "plateau (m/s)")):
        ax.set_xlabel(s["label"] if numeric else s["name"])
        ax.set_ylabel(what)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    ens = any(t.get("seed") is not None for t in tasks)
    fig.suptitle(f"{s['name']}: metrics against the swept value" + (" (ensemble mean +- 1 sigma)" if ens else ""),
                 fontsize=10)
    fig.tight_layout()
    png = os.path.join(out, f"{s['name']}_metrics.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png


def write_metrics(out, spec, tasks):
    """sweep_metrics.csv: one row per run; a run the interrupt kept from finishing is 'not run'."""
    with open(os.path.join(out, "sweep_metrics.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["sweep", "value", "label", "seed", "status", "exit_code", "error"] + METRIC_COLUMNS + ["run_dir"])
        late = spec.get("accept_failed_after")
        for t in tasks:
            if t["rc"] is None:
                t["usable"], t["metrics"] = False, {c: "" for c in METRIC_COLUMNS}
                w.writerow([t["sweep"], t["value"], t["label"], "" if t["seed"] is None else t["seed"], "not run", "",
                            t["error"]] + ["" for _ in METRIC_COLUMNS] + [os.path.relpath(t["dir"], out)])
                continue
            t["usable"] = t["rc"] == 0
            if t["rc"] == 3 and late is not None:
                try:
                    ft = json.load(open(os.path.join(t["dir"], "summary.json"))).get("final_time") or 0.0
                except (OSError, ValueError):
                    ft = 0.0
                if ft >= float(late):
                    t["usable"] = True
                    t["error"] = f"failed at t = {ft:.3f} us, after {late} us: metrics kept ({t['error']})"
            m = metrics_row(t["dir"]) if t["usable"] else {c: "" for c in METRIC_COLUMNS}
            t["metrics"] = m
            w.writerow([t["sweep"], t["value"], t["label"], "" if t["seed"] is None else t["seed"],
                        "ok" if t["rc"] == 0 else "failed", t["rc"], t["error"]]
                       + [m[c] for c in METRIC_COLUMNS] + [os.path.relpath(t["dir"], out)])


def write_timings(out, tasks):
    """sweep_timings.csv: each run's wall seconds and threads (apart from the metrics, which are the
    same whichever scheduler ran them)."""
    with open(os.path.join(out, "sweep_timings.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run_dir", "wall_seconds", "threads"])
        for t in tasks:
            try:
                s = json.load(open(os.path.join(t["dir"], "summary.json")))
            except (OSError, ValueError):
                s = {}
            w.writerow([os.path.relpath(t["dir"], out), s.get("wall_seconds", ""), s.get("threads", "")])


def check_first_points(exe, base, spec_path, sweeps, tasks):
    """`crush check` on the first point of every sweep: a key the deck refuses (a typo in `set`)
    stops the sweep here, naming it, rather than failing every run."""
    for s in sweeps:
        t = next(t for t in tasks if t["sweep"] == s["name"])
        cmd = [exe, "check", base]
        for k, v in t["sets"].items():
            cmd += ["--set", f"{k}={v}"]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            lines = [l for l in p.stderr.splitlines() if l.strip()]
            fail(spec_path, f"sweep '{s['name']}': the deck refuses its first point "
                            f"({t['label']}): {lines[-1] if lines else 'exit ' + str(p.returncode)}")


def write_summary(out, sweeps, tasks):
    """Per sweep point: the ensemble's count, mean, std (n - 1), min and max of every metric."""
    with open(os.path.join(out, "sweep_summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        head = ["sweep", "value", "label", "runs_ok", "runs"]
        for c in METRIC_COLUMNS:
            head += [f"{c}_mean", f"{c}_std", f"{c}_min", f"{c}_max"]
        w.writerow(head)
        for s in sweeps:
            for i, v in enumerate(s["values"]):
                ts = [t for t in tasks if t["sweep"] == s["name"] and t["index"] == i]
                ok = [t for t in ts if t.get("usable")]
                row = [s["name"], v, ts[0]["label"], len(ok), len(ts)]
                for c in METRIC_COLUMNS:
                    xs = [float(t["metrics"][c]) for t in ok if t["metrics"].get(c) not in ("", None)]
                    if xs:
                        mean = sum(xs) / len(xs)
                        std = math.sqrt(sum((x - mean) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else 0.0
                        row += [mean, std, min(xs), max(xs)]
                    else:
                        row += ["", "", "", ""]
                w.writerow(row)
    print(f"crush sweep: {os.path.join(out, 'sweep_summary.csv')}")


def plot_bands(out, s, tasks, gauges):
    """Each point's ensemble: the mean gauge history and a +-1 sigma band, on a common time grid."""
    import numpy as np
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    drew = False
    styles = ["-", "--", ":", "-."]
    for i, v in enumerate(s["values"]):
        ok = [t for t in tasks if t["index"] == i and t.get("usable")]
        if not ok:
            continue
        for j, gname in enumerate(gauges):
            curves = []
            for t in ok:
                tt, g = plot_run.read_gauges(t["dir"])
                if gname in g:
                    t0 = plot_run.summary(t["dir"]).get("analysis_time_zero", 0.0)
                    curves.append((tt - t0, g[gname] * 1e4))
            if not curves:
                continue
            grid = np.linspace(0.0, min(c[0][-1] for c in curves), 600)
            ys = np.array([np.interp(grid, c[0], c[1]) for c in curves])
            mean, sd = ys.mean(axis=0), ys.std(axis=0, ddof=1) if len(ys) > 1 else np.zeros(len(grid))
            lab = f"{ok[0]['label']} ({len(ys)} packings)" if j == 0 else None
            ax.plot(grid, mean, styles[j % 4], color=f"C{i}", lw=1.4, label=lab)
            ax.fill_between(grid, mean - sd, mean + sd, color=f"C{i}", alpha=0.2, lw=0)
            drew = True
    if not drew:
        plt.close(fig)
        return None
    ax.set_xlabel("time after impact (us)")
    ax.set_ylabel("particle velocity (m/s)")
    names = {"-": "solid", "--": "dashed", ":": "dotted", "-.": "dash-dot"}
    ax.set_title(f"{s['name']}: ensemble mean +- 1 sigma; " +
                 ", ".join(f"{g} {names[styles[j % 4]]}" for j, g in enumerate(gauges)), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    fig.tight_layout()
    png = os.path.join(out, f"{s['name']}_bands.png")
    fig.savefig(png, dpi=130)
    plt.close(fig)
    return png


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec")
    ap.add_argument("--crush", default=os.environ.get("CRUSH_EXE", "crush"))
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--out", default=None)
    ap.add_argument("--no-run", action="store_true", help="only redo the tables and plots from the runs already in OUT")
    scheduler.add_arguments(ap)
    a = ap.parse_args()
    spec, base, sweeps = load_spec(a.spec)
    out = a.out or spec.get("out") or os.path.join("runs", "sweeps", os.path.splitext(os.path.basename(a.spec))[0])
    if a.jobs is not None:
        jobs = bounded_jobs("crush sweep", a.jobs)
    else:
        jobs = bounded_jobs("crush sweep", spec.get("jobs", 2), f"{a.spec}: jobs")
    claim_folder("crush sweep", out, ".crush_sweep", os.path.abspath(a.spec) + "\n")
    tasks = []
    seeds = spec.get("_seeds")
    common = {k: str(v) for k, v in (spec.get("set") or {}).items()}
    for s in sweeps:
        for i, v in enumerate(s["values"]):
            sets = dict(common)
            sets.update({k: evaluate(e, v) for k, e in s["set"].items()})
            if s.get("cases"):
                sets.update(s["cases"][i])
            label = s["labels"][i] if s.get("labels") else f"{s['label']} = {v:g}"
            for seed in (seeds or [None]):
                st = dict(sets)
                d = os.path.join(out, "runs", f"{s['name']}_{i:02d}")
                if seed is not None:
                    st[spec["ensemble"]["key"]] = seed
                    d += f"_seed{seed}"
                tasks.append(dict(sweep=s["name"], index=i, value=v, label=label, sets=st, seed=seed, dir=d))
    threads = run_threads(jobs)
    if not a.no_run:
        check_first_points(a.crush, base, a.spec, sweeps, tasks)
    print(f"crush sweep: {len(tasks)} runs of {base}"
          + (f" ({len(seeds)} packings per point)" if seeds else "") + f", {jobs} at a time"
          + (f", {threads} thread{'s' if threads > 1 else ''} each" if threads else "") + f", into {out}", flush=True)
    def existing(t):
        try:
            st = json.load(open(os.path.join(t["dir"], "summary.json"))).get("status")
        except (OSError, ValueError):
            return 1, "no run"
        return {"completed": (0, ""), "failed": (3, "failed")}.get(st, (1, st or "?"))
    runner.on_sigterm()
    kind, sopts = scheduler.options(a, spec.get("scheduler"), "crush sweep", a.spec)
    lock = scheduler.Lock("crush sweep", out)  # noqa: F841  (held until the sweep ends)
    done_runs = scheduler.Done(out)
    for t in tasks:
        t["rc"], t["error"] = None, "not run (interrupted)"
        t["argv"] = [a.crush, "run", base, "--out", t["dir"], "--quiet"] + [x for k, v in t["sets"].items()
                                                                          for x in ("--set", f"{k}={v}")]
        t["threads"] = threads
    counter = [0]

    def finished(t, rc, err):
        t["rc"], t["error"] = rc, err
        counter[0] += 1
        if rc == 0:
            done_runs.record(t, rc, err)
        status = "ok" if rc == 0 else f"FAILED ({err})"
        seed = f" seed {t['seed']}" if t["seed"] is not None else ""
        print(f"  [{counter[0]}/{len(tasks)}] {t['sweep']} {t['value']:g}{seed}: {status}", flush=True)
    todo = []
    for t in tasks:
        if a.no_run:
            finished(t, *existing(t))
        elif done_runs.lookup(t) is not None:  # finished before, same command: never run again
            finished(t, 0, "")
        else:
            todo.append(t)
    if len(todo) < len(tasks):
        print(f"crush sweep: {len(tasks) - len(todo)} runs finished before; {len(todo)} to run", flush=True)
    try:
        if todo:
            scheduler.make("crush sweep", kind, out, jobs, sopts).run(todo, finished)
    except KeyboardInterrupt:
        runner.end_children()
        for t in tasks:
            if t["rc"] == 130:
                t["rc"], t["error"] = None, "ended by the interrupt"
        done = [t for t in tasks if t["rc"] is not None]
        write_metrics(out, spec, tasks)
        runner.interrupted("crush sweep", f"{len(done)} of {len(tasks)} runs finished; their metrics are in "
                                          f"{os.path.join(out, 'sweep_metrics.csv')} (the others: 'not run'); "
                                          f"the same command goes on from there")
    write_metrics(out, spec, tasks)
    write_timings(out, tasks)
    if seeds:
        write_summary(out, sweeps, tasks)
        for s in sweeps:
            png = plot_bands(out, s, [t for t in tasks if t["sweep"] == s["name"]],
                             spec.get("gauges") or ["input", "transmitted"])
            if png:
                print(f"crush sweep: {png}")
    for s in sweeps:
        png = plot_metrics(out, s, [t for t in tasks if t["sweep"] == s["name"]],
                           spec.get("gauges") or ["input", "transmitted"])
        if png:
            print(f"crush sweep: {png}")
        ok = [t for t in tasks if t["sweep"] == s["name"] and t["rc"] == 0]
        if ok:
            png = plot_run.plot_gauges([t["dir"] for t in ok], [t["label"] for t in ok],
                                       os.path.join(out, f"{s['name']}_overlay.png"), spec.get("gauges"))
            print(f"crush sweep: {png}")
    print(f"crush sweep: {os.path.join(out, 'sweep_metrics.csv')}")
    return 0 if all(t["rc"] == 0 for t in tasks) else 1


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("crush sweep", main)
