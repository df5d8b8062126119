#!/usr/bin/env python3
"""crush calibrate: least-squares calibration of deck parameters against run metrics and gauge
histories, with the uncertainty of each parameter and the combinations the data leave undetermined.

usage: crush calibrate SPEC [--out DIR] [--jobs N] [--keep-runs]
                            [--scheduler local|slurm [--partition P] [--account A] [--time-limit T] [--retries N]]
                            (or: calibrate.py --crush EXE SPEC ...)

SPEC (YAML; every key checked, errors name file:line and the key, exit 2):
  base: ../sugar_continuum.yaml          # the deck, relative to the spec file
  set: {time.end: 12}                    # optional: deck keys fixed for every run
  parameters:                            # the deck keys fitted
    - key: materials.sugar.porous.menikoff_kober.P_c
      start: 1.0e-3
      bounds: [1.0e-4, 1.0e-2]
      scale: log                         # log (fit log10 of the value; default for positive values) | linear
  targets:                               # each adds residuals (model - value) / sigma
    - metric: gauge_metrics.transmitted.onset_us      # a number in the run's summary.json
      value: 7.12
      sigma: 0.05
    - interval: [gauge_metrics.input.onset_us, gauge_metrics.transmitted.onset_us]  # second - first
      value: 4.40
      sigma: 0.05
    - history: reference.csv             # CSV: time (us), velocity; relative to the spec file
      gauge: transmitted                 # the gauge's x velocity (gauges.csv column <gauge>_u)
      window: [6.0, 12.0]                # us
      noise: 5.0e-4                      # one sigma of the reference, in its units
      units: cm/us                       # cm/us (default) | m/s
  priors:                                # optional: (value - mean) / sigma, in the key's units
    - {key: materials.sugar.strength.shear_modulus, mean: 0.1, sigma: 0.05}
  fd_step: 0.01                          # finite-difference step in the scaled parameter (docs/user-guide.md)
  max_iterations: 30
  ftol: 1.0e-8                           # stop when a step changes chi2 by less than this, relative (SciPy's ftol)
  xtol: 1.0e-6                           # ... or moves the scaled parameters by less than this, relative (xtol)
  jobs: 2                                # runs at a time
  profiles: true                         # 1-D profiles of the objective and the 2-D contour
  profile_points: 9
  scheduler: {type: slurm, partition: batch, time: "00:20:00"}   # optional: as crush sweep's (--scheduler wins)
  ensemble: {key: mesh.layers.stack.sugar.packing.seed, seeds: [1, 2, 3]}   # optional: every evaluation over
                                         # these members; a target is their mean, its sigma adds their standard error

The optimiser is SciPy's least_squares (trust-region reflective, bounds); the Jacobian is forward
finite differences in the scaled parameters (log10 or value / |start|), its runs made `jobs` at a
time; a step whose run fails is taken the other way (a backward difference). A run that fails is a penalty (every residual 100 sigma), never a crash.

Writes OUT/calibration.json (best, std, covariance, correlation, singular values of the scaled
Jacobian, the undetermined combinations, chi2), OUT/residuals.csv, OUT/iterations.csv,
OUT/fit_gauges.png (the fitted gauges against every history target, and the start), OUT/fit_metrics.png,
OUT/profile_<key>.png (the objective along each parameter, the others at their best) and
OUT/contour.png (the two most correlated parameters). Runs under OUT/runs/, each kept to what the
fit reads (summary.json, gauges.csv, the decks; --keep-runs keeps snapshots, checkpoints and the
rest). A progress line follows every run of the profiles and the contour. Ctrl-C (or SIGTERM)
ends the runs still going, writes iterations.csv so far, and exits 130; the same command with the
same --out goes on, reading the runs that finished instead of running them again.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import subprocess
import sys
import threading
import time

import numpy as np
import yaml
if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools import runner, scheduler  # noqa: E402
from crush_tools.common import bounded_jobs, claim_folder, load_spec_yaml, read_spec_text  # noqa: E402

PENALTY = 100.0  # residual (in sigma) of every target of a failed run
CURRENT = {}  # the fit in progress (out, keys, iteration log): what an interrupt writes


# ------------------------------------------------------------------ spec, checked like a deck ----
class SpecError(Exception):
    pass


def compose_lines(path):
    """The spec as Python data, and the line of every key path ('a.b[0].c' -> line)."""
    text = read_spec_text("crush calibrate", path)  # a regular file of at most 16 MB, UTF-8
    data = load_spec_yaml("crush calibrate", path)  # exit 2 on a key given twice
    try:
        node = yaml.compose(text)
    except yaml.YAMLError as e:
        raise SpecError(f"{path}: not valid YAML: {e}")
    if node is None:
        raise SpecError(f"{path}: the spec is empty")
    lines = {}

    def walk(n, where):  # the data come from safe_load; this only records where each key is
        lines[where] = n.start_mark.line + 1
        if isinstance(n, yaml.MappingNode):
            for k, v in n.value:
                p = f"{where}.{k.value}" if where else k.value
                lines[p] = k.start_mark.line + 1
                walk(v, p)
        elif isinstance(n, yaml.SequenceNode):
            for i, v in enumerate(n.value):
                walk(v, f"{where}[{i}]")

    walk(node, "")
    return data, lines


class Spec:
    def __init__(self, path):
        self.path = path
        self.data, self.lines = compose_lines(path)
        self.dir = os.path.dirname(os.path.abspath(path))
        d = self.data
        if not isinstance(d, dict):
            self.fail("", "must be a map with keys base, parameters, targets")
        self.keys(d, "", {"base", "set", "parameters", "targets", "priors", "fd_step", "max_iterations", "jobs",
                          "profiles", "profile_points", "title", "scheduler", "ensemble",
                          "ftol", "xtol"}, {"base", "parameters", "targets"})
        self.base = os.path.normpath(os.path.join(self.dir, self.string(d["base"], "base")))
        if not os.path.exists(self.base):
            self.fail("base", f"the deck {self.base} does not exist")
        s = d.get("set") or {}
        if not isinstance(s, dict):
            self.fail("set", "must be a map of deck key: value")
        self.sets = {str(k): str(v) for k, v in s.items()}
        self.params = []
        if not isinstance(d["parameters"], list) or not d["parameters"]:
            self.fail("parameters", "a non-empty list of {key, start, bounds, scale}")
        for i, p in enumerate(d["parameters"]):
            w = f"parameters[{i}]"
            self.keys(p, w, {"key", "start", "bounds", "scale"}, {"key", "start", "bounds"})
            key = self.string(p["key"], f"{w}.key")
            start = self.number(p["start"], f"{w}.start")
            b = p["bounds"]
            if not (isinstance(b, list) and len(b) == 2):
                self.fail(f"{w}.bounds", "must be [low, high]")
            lo, hi = self.number(b[0], f"{w}.bounds"), self.number(b[1], f"{w}.bounds")
            if not lo < hi:
                self.fail(f"{w}.bounds", f"low {lo:g} must be below high {hi:g}")
            if not lo <= start <= hi:
                self.fail(f"{w}.start", f"{start:g} is outside the bounds [{lo:g}, {hi:g}]")
            scale = p.get("scale", "log" if lo > 0 else "linear")
            if scale not in ("log", "linear"):
                self.fail(f"{w}.scale", f"'{scale}': log or linear")
            if scale == "log" and lo <= 0:
                self.fail(f"{w}.scale", "log needs positive bounds")
            if scale == "linear" and start == 0:
                self.fail(f"{w}.start", "a linear parameter needs a nonzero start (its scale)")
            if key in [q["key"] for q in self.params]:
                self.fail(f"{w}.key", f"'{key}' is fitted twice")
            self.params.append(dict(key=key, start=start, lo=lo, hi=hi, scale=scale))
        self.targets = []
        if not isinstance(d["targets"], list) or not d["targets"]:
            self.fail("targets", "a non-empty list of metric, interval or history targets")
        for i, t in enumerate(d["targets"]):
            w = f"targets[{i}]"
            if not isinstance(t, dict):
                self.fail(w, "must be a map")
            kinds = [k for k in ("metric", "interval", "history") if k in t]
            if len(kinds) != 1:
                self.fail(w, "exactly one of metric, interval, history")
            kind = kinds[0]
            if kind == "history":
                self.keys(t, w, {"history", "gauge", "window", "noise", "units"}, {"history", "gauge", "noise"})
                f = os.path.join(self.dir, self.string(t["history"], f"{w}.history"))
                try:
                    ref = np.loadtxt(f, delimiter=",", skiprows=1, ndmin=2)
                except (OSError, ValueError) as e:
                    self.fail(f"{w}.history", f"cannot read {f} as CSV (time, velocity): {e}")
                if ref.shape[1] < 2 or ref.shape[0] < 2:
                    self.fail(f"{w}.history", f"{f}: needs columns time, velocity and two rows or more")
                bad = np.nonzero(~np.isfinite(ref[:, :2]).all(axis=1))[0]
                if bad.size:
                    self.fail(f"{w}.history", f"{f}:{int(bad[0]) + 2}: a value that is not a finite number "
                                              f"({', '.join(str(x) for x in ref[bad[0], :2])})")
                units = t.get("units", "cm/us")
                if units not in ("cm/us", "m/s"):
                    self.fail(f"{w}.units", f"'{units}': cm/us or m/s")
                win = t.get("window", [float(ref[0, 0]), float(ref[-1, 0])])
                if not (isinstance(win, list) and len(win) == 2):
                    self.fail(f"{w}.window", "must be [t0, t1] in us")
                t0, t1 = self.number(win[0], f"{w}.window"), self.number(win[1], f"{w}.window")
                m = (ref[:, 0] >= t0) & (ref[:, 0] <= t1)
                if m.sum() < 1:
                    self.fail(f"{w}.window", f"no reference sample in [{t0:g}, {t1:g}] us")
                noise = self.positive(t["noise"], f"{w}.noise")
                scale = 1e-4 if units == "m/s" else 1.0  # to cm/us
                self.targets.append(dict(kind=kind, name=f"{t['gauge']} history", gauge=self.string(t["gauge"], f"{w}.gauge"),
                                         t=ref[m, 0], v=ref[m, 1] * scale, sigma=noise * scale, file=f))
            else:
                self.keys(t, w, {kind, "value", "sigma"}, {kind, "value", "sigma"})
                if kind == "interval":
                    a = t["interval"]
                    if not (isinstance(a, list) and len(a) == 2 and all(isinstance(x, str) for x in a)):
                        self.fail(f"{w}.interval", "must be [first metric, second metric]")
                    paths = [str(x) for x in a]
                else:
                    paths = [self.string(t["metric"], f"{w}.metric")]
                self.targets.append(dict(kind=kind, name=" - ".join(reversed(paths)) if kind == "interval" else paths[0],
                                         paths=paths, value=self.number(t["value"], f"{w}.value"),
                                         sigma=self.positive(t["sigma"], f"{w}.sigma")))
        self.priors = []
        for i, p in enumerate(d.get("priors") or []):
            w = f"priors[{i}]"
            self.keys(p, w, {"key", "mean", "sigma"}, {"key", "mean", "sigma"})
            key = self.string(p["key"], f"{w}.key")
            if key not in [q["key"] for q in self.params]:
                self.fail(f"{w}.key", f"'{key}' is not one of the fitted parameters")
            self.priors.append(dict(key=key, mean=self.number(p["mean"], f"{w}.mean"),
                                    sigma=self.positive(p["sigma"], f"{w}.sigma")))
        self.fd_step = self.positive(d.get("fd_step", 0.01), "fd_step")
        if self.fd_step > 0.2:
            self.fail("fd_step", f"{self.fd_step:g} is not a derivative step (at most 0.2 in the scaled parameter)")
        self.max_iter = self.integer(d.get("max_iterations", 30), "max_iterations", 1, 1000)
        # the optimiser's stopping rules (SciPy's): a noisy objective (a chaotic case's ensemble
        # mean) needs them at its noise, or the fit spends its budget reading round-off
        self.ftol = self.positive(d.get("ftol", 1e-8), "ftol")
        self.xtol = self.positive(d.get("xtol", 1e-6), "xtol")
        for k in ("ftol", "xtol"):
            if getattr(self, k) >= 0.5:
                self.fail(k, f"{getattr(self, k):g} is not a tolerance (a relative change below 0.5)")
        self.jobs = self.integer(d.get("jobs", 2), "jobs", 1, 64)
        self.scheduler = d.get("scheduler")  # checked by scheduler.options
        self.ensemble = None  # {key, seeds}: every evaluation over these values of key (packing seeds)
        if "ensemble" in d:
            e = d["ensemble"]
            if not isinstance(e, dict):
                self.fail("ensemble", "a map: {key: <deck key>, seeds: [1, 2, 3]}")
            self.keys(e, "ensemble", {"key", "seeds"}, {"key", "seeds"})
            seeds = e["seeds"]
            if (not isinstance(seeds, list) or not 2 <= len(seeds) <= 100
                    or not all(isinstance(x, int) and not isinstance(x, bool) for x in seeds) or len(set(seeds)) != len(seeds)):
                self.fail("ensemble.seeds", "2 to 100 different whole numbers (an ensemble of one is no ensemble)")
            self.ensemble = dict(key=self.string(e["key"], "ensemble.key"), seeds=list(seeds))
        self.profiles = bool(d.get("profiles", True))
        self.profile_points = self.integer(d.get("profile_points", 9), "profile_points", 3, 41)

    def fail(self, where, msg):
        line = self.lines.get(where, self.lines.get(where.split("[")[0], None)) if where else None
        loc = f"{self.path}:{line}" if line else self.path
        raise SpecError(f"{loc}: key '{where}': {msg}" if where else f"{loc}: {msg}")

    def keys(self, d, where, allowed, required):
        if not isinstance(d, dict):
            self.fail(where, "must be a map")
        for k in d:
            if k not in allowed:
                self.fail(f"{where}.{k}" if where else k, f"unknown key; allowed here: {', '.join(sorted(allowed))}")
        for k in sorted(required):
            if k not in d:
                self.fail(where, f"needs '{k}'")

    def string(self, v, where):
        if not isinstance(v, str) or not v:
            self.fail(where, "must be a non-empty string")
        return v

    def number(self, v, where):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            self.fail(where, f"must be a finite number (got {v!r})")
        return float(v)

    def positive(self, v, where):
        x = self.number(v, where)
        if not x > 0:
            self.fail(where, f"must be positive (got {x:g})")
        return x

    def integer(self, v, where, lo, hi):
        if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
            self.fail(where, f"must be an integer in [{lo}, {hi}] (got {v!r})")
        return v


# ------------------------------------------------------------------ the model -------------------
class Model:
    """Runs of the base deck at scaled parameters theta; residuals; a cache per theta."""

    def __init__(self, spec, exe, out):
        self.s, self.exe, self.out = spec, exe, out
        self.cache = {}
        self.nruns = 0
        self.lock = threading.Lock()
        self.keep_runs = False
        self.progress = None  # [label, done, total, start time] while a profile or contour runs
        self.sched = None     # scheduler.Local or scheduler.Slurm
        self.members = {}     # theta -> {seed: that member's run}, until all of an ensemble are in
        self.made = []        # the run folders this calibration asked for (the only ones it trims)
        self.done = None      # scheduler.Done: the runs finished before in this --out

    # scaled <-> natural
    def natural(self, th):
        return [10.0 ** x if p["scale"] == "log" else x * abs(p["start"]) for x, p in zip(th, self.s.params)]

    def scaled(self, v):
        return np.array([math.log10(x) if p["scale"] == "log" else x / abs(p["start"]) for x, p in zip(v, self.s.params)])

    def dnat(self, th):  # d value / d theta
        return np.array([math.log(10.0) * 10.0 ** x if p["scale"] == "log" else abs(p["start"])
                         for x, p in zip(th, self.s.params)])

    def task(self, th, tag):
        """The run of theta: its folder and command line (numbered in the order they are asked for,
        so the same fit asks for the same runs in the same folders)."""
        with self.lock:
            self.nruns += 1
            d = os.path.join(self.out, "runs", f"{tag}_{self.nruns:04d}")
        cmd = [self.exe, "run", self.s.base, "--out", d, "--quiet"]
        for k, v in self.s.sets.items():
            cmd += ["--set", f"{k}={v}"]
        for p, v in zip(self.s.params, self.natural(th)):
            cmd += ["--set", f"{p['key']}={v!r}"]
        threads = None
        if self.s.jobs > 1 and "OMP_NUM_THREADS" not in os.environ:
            threads = 1  # jobs runs side by side, one core each (results do not depend on it)
        key = tuple(float(x) for x in th)
        if not self.s.ensemble:
            self.made.append(d)
            return [dict(dir=d, argv=cmd, threads=threads, key=key, seed=None)]
        e = self.s.ensemble  # one run per member, in folders <run>_seed<s>
        self.made += [f"{d}_seed{sd}" for sd in e["seeds"]]
        return [dict(dir=f"{d}_seed{sd}", argv=[x if x != d else f"{d}_seed{sd}" for x in cmd] + ["--set", f"{e['key']}={sd}"],
                     threads=threads, key=key, seed=sd) for sd in e["seeds"]]

    def finish(self, t, rc, err):
        if rc == 2:  # a deck error is the spec's fault: stop, naming it
            raise SpecError(f"{self.s.path}: a run was refused by the deck: {err}")
        if not self.keep_runs:
            self.trim(t["dir"])
        if rc == 0:
            self.done.record(t, rc, err)
        members = self.members.setdefault(t["key"], {})
        members[t["seed"]] = dict(dir=t["dir"], ok=rc == 0, error=err if rc else "")
        need = len(self.s.ensemble["seeds"]) if self.s.ensemble else 1
        if len(members) == need:  # every member of this evaluation is in
            ms = [members[sd] for sd in (self.s.ensemble["seeds"] if self.s.ensemble else [None])]
            res = dict(dir=ms[0]["dir"], dirs=[m["dir"] for m in ms], ok=all(m["ok"] for m in ms),
                       error=next((m["error"] for m in ms if not m["ok"]), ""))
            res["r"] = self.residuals(res)
            self.cache[t["key"]] = res
        if self.progress is not None:
            self.progress[1] += 1
            label, done, total, t0 = self.progress
            print(f"  {label}: run {done}/{total}  ({self.nruns} runs in all, {time.monotonic() - t0:.0f} s)", flush=True)

    def run(self, th, tag):
        return self.batch([th], tag)[0]

    @staticmethod
    def trim(d):
        """Keep what the fit reads (summary.json, gauges.csv) and the decks; drop the snapshots,
        checkpoints, tracer histories, final zones and dt history of a run the calibration made."""
        import glob
        import shutil
        for pat in ("snap_*.h5", "fields.xdmf", "histories.h5", "final_zones.csv", "dt_history.csv"):
            for f in glob.glob(os.path.join(d, pat)):
                os.remove(f)
        shutil.rmtree(os.path.join(d, "checkpoints"), ignore_errors=True)

    def model_values(self, res):
        """Per target: the model's value(s), or None; with an ensemble the mean over its members,
        and res["spread"] the members' standard error of that mean (std / sqrt(n), n - 1)."""
        each = [self.run_values(d) for d in res.get("dirs", [res["dir"]])]
        out, spread = [], []
        for i, _ in enumerate(self.s.targets):
            vs = [e[i] for e in each]
            if any(v is None for v in vs):
                out.append(None)
                spread.append(None)
                continue
            a = np.array(vs, dtype=float)
            out.append(a.mean(axis=0) if len(vs) > 1 else vs[0])
            spread.append(a.std(axis=0, ddof=1) / math.sqrt(len(vs)) if len(vs) > 1 else 0.0)
        res["spread"] = spread
        return out

    def run_values(self, d):
        """Per target: one run's value(s), or None."""
        res = dict(dir=d)
        try:
            summ = json.load(open(os.path.join(res["dir"], "summary.json")))
        except (OSError, ValueError):
            return [None] * len(self.s.targets)
        g = None
        out = []
        for t in self.s.targets:
            if t["kind"] == "history":
                if g is None:
                    try:
                        g = np.genfromtxt(os.path.join(res["dir"], "gauges.csv"), delimiter=",", names=True)
                    except (OSError, ValueError):
                        g = False
                col = f"{t['gauge']}_u"
                if g is False or col not in (g.dtype.names or ()):
                    out.append(None)
                    continue
                if g["time"][-1] < t["t"][-1]:
                    out.append(None)  # the run ended before the window
                    continue
                out.append(np.interp(t["t"], g["time"], g[col]))
            else:
                vals = []
                for p in t["paths"]:
                    v = summ
                    for k in p.split("."):
                        v = v.get(k) if isinstance(v, dict) else None
                    vals.append(v if isinstance(v, (int, float)) and not isinstance(v, bool) else None)
                if any(v is None for v in vals):
                    out.append(None)
                elif t["kind"] == "interval":
                    out.append(vals[1] - vals[0])
                else:
                    out.append(vals[0])
        return out

    def residuals(self, res):
        vals = self.model_values(res) if res["ok"] else [None] * len(self.s.targets)
        if self.s.ensemble and res["ok"] and "sigma_ensemble" not in self.s.targets[0]:
            # the ensemble's standard error, from the first evaluation (the start point), added to
            # each target's sigma in quadrature and kept for the whole fit (a sigma that moved with
            # theta would make the objective noisy)
            for t, sp in zip(self.s.targets, res["spread"]):
                se = 0.0 if sp is None else float(np.sqrt(np.mean(np.square(sp))))
                t["sigma_measurement"] = t["sigma"]
                t["sigma_ensemble"] = se
                t["sigma"] = math.sqrt(t["sigma"] ** 2 + se ** 2)
        r = []
        for t, v in zip(self.s.targets, vals):
            n = len(t["t"]) if t["kind"] == "history" else 1
            if v is None:
                r += [PENALTY] * n
            elif t["kind"] == "history":
                r += list((v - t["v"]) / t["sigma"])
            else:
                r.append((v - t["value"]) / t["sigma"])
        res["values"] = vals
        return np.array(r)

    def prior_residuals(self, th):
        v = dict(zip([p["key"] for p in self.s.params], self.natural(th)))
        return np.array([(v[p["key"]] - p["mean"]) / p["sigma"] for p in self.s.priors])

    def batch(self, thetas, tag, label=None):
        """The runs of every theta not run yet, through the scheduler (local: `jobs` at a time;
        slurm: one job array); a run finished before with the same command is read, not redone."""
        keys = [tuple(float(x) for x in th) for th in thetas]
        todo, seen = [], set()
        for th, k in zip(thetas, keys):
            if k in self.cache or k in seen:
                continue
            seen.add(k)
            for t in self.task(th, tag):
                if self.done.lookup(t) is not None:
                    self.finish(t, 0, "")
                else:
                    todo.append(t)
        if label:  # a progress line per run
            self.progress = [label, 0, len(todo), time.monotonic()]
        try:
            if todo:
                self.sched.run(todo, self.finish)
        finally:
            self.progress = None
        return [self.cache[k] for k in keys]


# ------------------------------------------------------------------ the fit ---------------------
def fd_points(model, th, lo, hi, h):
    pts = []
    for i in range(len(th)):
        step = h if th[i] + h <= hi[i] else -h  # forward, or backward at the upper bound
        p = np.array(th, dtype=float)
        p[i] += step
        pts.append((p, step))
    return pts


def jacobian(model, th, lo, hi, h, tag):
    pts = fd_points(model, th, lo, hi, h)
    runs = model.batch([th] + [p for p, _ in pts], tag)
    r0 = runs[0]["r"]
    # a step whose run failed (a packing that fails past some strength) says nothing about the
    # slope at th: the step the other way instead, when the centre ran and the bound allows it
    if runs[0]["ok"]:
        back = [j for j, ((p, step), rr) in enumerate(zip(pts, runs[1:]))
                if not rr["ok"] and lo[j] <= th[j] - step <= hi[j]]
        if back:
            alt = []
            for j in back:
                p = np.array(th, dtype=float)
                p[j] -= pts[j][1]
                alt.append((p, -pts[j][1]))
            alt_runs = model.batch([p for p, _ in alt], tag)
            for j, (p, step), rr in zip(back, alt, alt_runs):
                print(f"  (the step in {model.s.params[j]['key']} failed: {runs[1 + j].get('error', '')}; "
                      f"the {'backward' if step < 0 else 'forward'} difference instead)", flush=True)
                pts[j] = (p, step)
                runs[1 + j] = rr
    J = np.zeros((len(r0), len(th)))
    for j, ((p, step), rr) in enumerate(zip(pts, runs[1:])):
        J[:, j] = (rr["r"] - r0) / step
    if model.s.priors:
        v0 = model.prior_residuals(th)
        Jp = np.zeros((len(v0), len(th)))
        for j, (p, step) in enumerate(pts):
            Jp[:, j] = (model.prior_residuals(p) - v0) / step
        J = np.vstack([J, Jp])
    return J


def analyse(model, J, th):
    """Covariance, correlation, singular values and the undetermined combinations, from J (scaled)."""
    # full V: with fewer residuals than parameters the missing singular values are zero, and their
    # directions are exactly the ones the data leave undetermined
    U, sv, Vt = np.linalg.svd(J, full_matrices=True)
    sv = np.concatenate([sv, np.zeros(Vt.shape[0] - sv.size)])
    smax = sv.max() if sv.size else 0.0
    null = sv <= 1e-6 * smax  # no information at all along these (to round-off of the Jacobian)
    keys = [p["key"] for p in model.s.params]
    C_th = np.zeros((len(th), len(th)))
    for s, v, z in zip(sv, Vt, null):
        if not z:
            C_th += np.outer(v, v) / s ** 2
    # a parameter with a component in a null direction has no finite uncertainty: inf
    infinite = np.zeros(len(th), dtype=bool)
    for v, z in zip(Vt, null):
        if z:
            infinite |= np.abs(v) > 1e-3
    D = model.dnat(th)
    C = C_th * np.outer(D, D)
    # conditional: the uncertainty within the determined subspace (what it would be were the
    # undetermined combinations fixed by other knowledge)
    std_cond = np.sqrt(np.diag(C))
    th_std = np.where(infinite, np.inf, np.sqrt(np.diag(C_th)))
    std = np.where(infinite, np.inf, np.sqrt(np.diag(C)))
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = C / np.outer(np.where(infinite, np.nan, std), np.where(infinite, np.nan, std))
    determined = []
    for s, v in zip(sv, Vt):
        if not (s < 1.0 or s <= 1e-6 * smax):
            v = v / np.abs(v).max()
            determined.append(dict(singular_value=float(s), one_sigma_extent_scaled=1.0 / s,
                                   combination={k: round(float(c), 4) for k, c in zip(keys, v) if abs(c) > 1e-3}))
    undetermined = []
    for s, v in zip(sv, Vt):
        # a direction along which one sigma of the fit spans more than one unit of the scaled
        # parameters (a decade for log ones, the start value for linear ones), or a null direction
        if s < 1.0 or s <= 1e-6 * smax:
            v = v / np.abs(v).max()
            undetermined.append(dict(singular_value=float(s), one_sigma_extent_scaled=(1.0 / s if s > 1e-6 * smax else None),
                                     combination={k: round(float(c), 4) for k, c in zip(keys, v) if abs(c) > 1e-3},
                                     meaning="the fit does not constrain moving the parameters (log10 for log ones, "
                                             "value/|start| for linear ones) along this direction"))
    return dict(C=C, std=std, th_std=th_std, corr=corr, sv=sv, undetermined=undetermined, determined=determined, std_cond=std_cond,
                th_std_cond=np.sqrt(np.diag(C_th)))


def fin(x):
    """A float for JSON, None where it is not finite (an undetermined parameter's sigma)."""
    return float(x) if np.isfinite(x) else None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec")
    ap.add_argument("--crush", default=os.environ.get("CRUSH_EXE", "crush"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--jobs", type=int, default=None)
    ap.add_argument("--no-plots", action="store_true")
    scheduler.add_arguments(ap)
    ap.add_argument("--keep-runs", action="store_true",
                    help="keep every run's snapshots, checkpoints and histories (default: only what the fit reads)")
    a = ap.parse_args()
    try:
        spec = Spec(a.spec)
    except SpecError as e:
        print(f"crush calibrate: error: {e}", file=sys.stderr)
        return 2
    if a.jobs is not None:
        spec.jobs = bounded_jobs("crush calibrate", a.jobs)
    out = a.out or os.path.join("runs", "calibrate", os.path.splitext(os.path.basename(a.spec))[0])
    claim_folder("crush calibrate", out, ".crush_calibration", os.path.abspath(a.spec) + "\n")
    try:
        from scipy.optimize import least_squares
    except ImportError:
        print("crush calibrate: error: SciPy is missing (bash ci/setup.sh installs python3-scipy)", file=sys.stderr)
        return 2
    model = Model(spec, a.crush, out)
    model.keep_runs = a.keep_runs
    kind, sopts = scheduler.options(a, spec.scheduler, "crush calibrate", a.spec)
    lock = scheduler.Lock("crush calibrate", out)  # noqa: F841  (held until the calibration ends)
    for stale in ("calibration.json", "residuals.csv", "iterations.csv"):  # a previous fit's results
        try:  # (crush's own files in crush's folder): never left beside runs they no longer describe
            os.remove(os.path.join(out, stale))
        except OSError:
            pass
    model.done = scheduler.Done(out)
    model.sched = scheduler.make("crush calibrate", kind, out, spec.jobs, sopts)
    runner.on_sigterm()
    try:
        return calibrate(a, spec, model, out)
    except OSError as e:  # a result that cannot be written: the file and the reason
        print(f"crush calibrate: error: cannot write {e.filename or out}: {e.strerror or e}", file=sys.stderr)
        return 6
    except (KeyboardInterrupt, runner.Interrupted):
        runner.end_children()
        if CURRENT.get("log") is not None:
            write_iterations(CURRENT["out"], CURRENT["keys"], CURRENT["log"])
        if not model.keep_runs:  # the runs the interrupt ended too (only folders this calibration made)
            for d in model.made:  # and its staging folder, where crush leaves a run it was told to stop
                model.trim(d)
                model.trim(d + ".partial")
        runner.interrupted("crush calibrate", f"after {model.nruns} runs; the iterations so far are in "
                                              f"{os.path.join(out, 'iterations.csv')}")


def write_atomic(path, text):
    """Write a result through a temporary beside it, renamed into place: a full disk or a crash
    leaves the previous file whole."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def write_iterations(out, keys, log):
    with open(os.path.join(out, "iterations.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["iteration", "chi2"] + keys + ["runs"])
        w.writerows(log)


def in_words(comb, short, scale):
    """A combination of scaled parameters in words: '1.00 log10(P_c) - 0.52 log10(G)'."""
    terms = []
    lead = max(comb.values(), key=abs) if comb else 1.0
    sign = -1.0 if lead < 0 else 1.0  # a direction's sign is arbitrary: lead with a positive term
    for k, c in sorted(((k, sign * c) for k, c in comb.items()), key=lambda kv: -abs(kv[1])):
        name = f"log10({short[k]})" if scale[k] == "log" else f"{short[k]}/|start|"
        terms.append(("- " if c < 0 else "+ ") + f"{abs(c):.2f} {name}")
    text = " ".join(terms)
    return text[2:] if text.startswith("+ ") else text


def calibrate(a, spec, model, out):
    from scipy.optimize import least_squares
    # every deck key of the spec, checked by the deck's own schema before anything runs
    def refused(extra):
        cmd = [a.crush, "check", spec.base]
        for k, v in list(spec.sets.items()) + extra:
            cmd += ["--set", f"{k}={v}"]
        pr = subprocess.run(cmd, capture_output=True, text=True)
        if pr.returncode == 0:
            return None
        lines = [l for l in pr.stderr.splitlines() if "error" in l]
        return lines[-1] if lines else pr.stderr.strip() or f"exit {pr.returncode}"
    why = refused([(p["key"], repr(p["start"])) for p in spec.params])
    if why:
        where = "set"
        for i, p in enumerate(spec.params):
            if refused([(p["key"], repr(p["start"]))]):
                where = f"parameters[{i}].key"
                break
        try:
            spec.fail(where, f"the deck refuses it: {why}")
        except SpecError as e:
            print(f"crush calibrate: error: {e}", file=sys.stderr)
            return 2
    th0 = model.scaled([p["start"] for p in spec.params])
    lo = model.scaled([p["lo"] for p in spec.params])
    hi = model.scaled([p["hi"] for p in spec.params])
    h = spec.fd_step
    keys = [p["key"] for p in spec.params]
    short = [k.split(".")[-1] if sum(q.split(".")[-1] == k.split(".")[-1] for q in keys) == 1 else k for k in keys]
    nres = sum(len(t["t"]) if t["kind"] == "history" else 1 for t in spec.targets) + len(spec.priors)
    print(f"crush calibrate: {len(keys)} parameters, {nres} residuals from {len(spec.targets)} targets, "
          f"{spec.jobs} runs at a time, into {out}", flush=True)
    log = []
    state = dict(it=0)
    CURRENT.update(out=out, keys=keys, log=log)

    def fun(th):
        r = model.run(np.clip(th, lo, hi), "eval")["r"]
        return np.concatenate([r, model.prior_residuals(th)]) if spec.priors else r

    def jac(th):
        th = np.clip(th, lo, hi)
        J = jacobian(model, th, lo, hi, h, "fd")
        state["it"] += 1
        r = fun(th)
        cost = float(r @ r)
        res = model.run(th, "eval")
        flag = "" if res["ok"] else f"  (run failed: {res['error']}: penalty)"
        if res["ok"]:
            miss = [t["name"] for t, v in zip(spec.targets, res["values"]) if v is None]
            if miss:
                flag = f"  (no value for {', '.join(miss)}: penalty)"
        vals = model.natural(th)
        print(f"  iteration {state['it']:2d}: chi2 {cost:.6g}  " + "  ".join(f"{s} {v:.6g}" for s, v in zip(short, vals))
              + f"  ({model.nruns} runs){flag}", flush=True)
        log.append([state["it"], cost] + list(vals) + [model.nruns])
        return J

    try:
        # the start point first (the fit's own first evaluation, cached): a target its completed run
        # has no value for is the spec's mistake (a misspelt metric or gauge), not a penalty to fit
        first = model.run(np.clip(th0, lo, hi), "eval")
        if first["ok"]:
            miss = [t["name"] for t, v in zip(spec.targets, first["values"]) if v is None]
            if miss:
                raise SpecError(f"{spec.path}: the start point's run ({first['dir']}) completed but has no value for "
                                f"the target(s) {', '.join(miss)}: a misspelt metric or gauge name?")
        fit = least_squares(fun, np.clip(th0, lo, hi), jac=jac, bounds=(lo, hi), method="trf", x_scale=1.0,
                            max_nfev=spec.max_iter, xtol=spec.xtol, ftol=spec.ftol, gtol=1e-8)
    except SpecError as e:
        print(f"crush calibrate: error: {e}", file=sys.stderr)
        return 2
    th = fit.x
    J = jacobian(model, th, lo, hi, h, "fd")
    best_run = model.run(th, "eval")
    r = fun(th)
    an = analyse(model, J, th)
    best = model.natural(th)
    dof = max(1, len(r) - len(th))
    result = dict(
        spec=os.path.abspath(spec.path), base=spec.base, optimiser="scipy.optimize.least_squares (trf, bounds)",
        status=fit.message, converged=bool(fit.success), iterations=state["it"], runs=model.nruns,
        fd_step_scaled=h, chi2=float(r @ r), dof=dof, chi2_per_dof=float(r @ r) / dof,
        best={k: v for k, v in zip(keys, best)}, start={k: p["start"] for k, p in zip(keys, spec.params)},
        std={k: fin(s) for k, s in zip(keys, an["std"])},
        determined={k: bool(np.isfinite(s)) for k, s in zip(keys, an["std"])},
        std_conditional={k: fin(s) for k, s in zip(keys, an["std_cond"])},
        scale={k: p["scale"] for k, p in zip(keys, spec.params)},
        std_scaled={k: fin(s) for k, s in zip(keys, an["th_std"])},
        at_bound={k: bool(abs(t - l) < 1e-9 or abs(t - u) < 1e-9) for k, t, l, u in zip(keys, th, lo, hi)},
        covariance=[[fin(x) for x in row] for row in an["C"]],
        correlation=[[fin(x) for x in row] for row in an["corr"]], parameter_order=keys,
        singular_values=[float(s) for s in an["sv"]], determined_combinations=an["determined"],
        undetermined=an["undetermined"],
        best_run=os.path.relpath(best_run["dir"], out), best_run_ok=best_run["ok"],
        targets=[dict(name=t["name"], value=(None if t["kind"] == "history" else t["value"]),
                      sigma=t["sigma"], fitted=(None if v is None or t["kind"] == "history" else float(v)),
                      **({} if not spec.ensemble else dict(
                          sigma_measurement=t["sigma_measurement"], sigma_ensemble=t["sigma_ensemble"],
                          sigma_ensemble_at_best=(None if sp is None else float(np.sqrt(np.mean(np.square(sp))))))))
                 for t, v, sp in zip(spec.targets, best_run["values"], best_run.get("spread") or [None] * len(spec.targets))],
        ensemble=spec.ensemble)
    any_ok = any(r["ok"] for r in model.cache.values())
    if not any_ok:  # every run failed: nothing was fitted
        result["converged"], result["status"] = False, "no run succeeded: every evaluation was a penalty"
    write_atomic(os.path.join(out, "calibration.json"), json.dumps(result, indent=1))
    with open(os.path.join(out, "residuals.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["target", "time_us", "target_value", "model_value", "sigma", "residual_sigma"])
        for t, v in zip(spec.targets, best_run["values"]):
            if t["kind"] == "history":
                for i in range(len(t["t"])):
                    mv = "" if v is None else v[i]
                    w.writerow([t["name"], t["t"][i], t["v"][i], mv, t["sigma"],
                                PENALTY if v is None else (v[i] - t["v"][i]) / t["sigma"]])
            else:
                w.writerow([t["name"], "", t["value"], "" if v is None else v, t["sigma"],
                            PENALTY if v is None else (v - t["value"]) / t["sigma"]])
        for p, pr in zip(spec.priors, model.prior_residuals(th) if spec.priors else []):
            w.writerow([f"prior {p['key']}", "", p["mean"], best[keys.index(p["key"])], p["sigma"], pr])
    write_iterations(out, keys, log)
    print(f"crush calibrate: {fit.message} after {state['it']} iterations, {model.nruns} runs; "
          f"chi2 {result['chi2']:.4g} ({len(r)} residuals, {len(th)} parameters)")
    shortk = dict(zip(keys, short))
    scale = {k: p["scale"] for k, p in zip(keys, spec.params)}
    none_alone = not any(np.isfinite(s) for s in an["std"])
    if none_alone and an["determined"]:  # what the data do fix comes first, in words
        print("  no parameter is determined on its own; the data determine these combinations:")
        for u in an["determined"]:
            print(f"    {in_words(u['combination'], shortk, scale)}  to +- {1.0 / u['singular_value']:.3g} "
                  f"(singular value {u['singular_value']:.3g})")
    if spec.ensemble:  # each target's sigma: the measurement's and the ensemble's, in quadrature
        for t in result["targets"]:
            print(f"  target {t['name']}: sigma {t['sigma']:.3g} = measurement {t['sigma_measurement']:.3g} (+) "
                  f"packing-to-packing {t['sigma_ensemble']:.3g} ({len(spec.ensemble['seeds'])} members; "
                  f"{t['sigma_ensemble_at_best'] if t['sigma_ensemble_at_best'] is None else round(t['sigma_ensemble_at_best'], 4)} at the best)")
    for k, v, s, sc in zip(short, best, an["std"], an["std_cond"]):
        print(f"  {k:>24s} = {v:.6g} +- {s:.3g}" if np.isfinite(s) else
              f"  {k:>24s} = {v:.6g} (UNDETERMINED; +- {sc:.3g} with the undetermined combinations fixed)")
    if not none_alone:
        for u in an["determined"]:
            print(f"  determined: {in_words(u['combination'], shortk, scale)} (singular value {u['singular_value']:.3g})")
    for u in an["undetermined"]:
        print(f"  UNDETERMINED: {in_words(u['combination'], shortk, scale)} (singular value {u['singular_value']:.3g})")
    if not a.no_plots:
        from crush_tools import plot_calibration
        plot_calibration.plot_all(model, spec, out, th, an, lo, hi, fun, keys, short)
    print(f"crush calibrate: {os.path.join(out, 'calibration.json')}")
    if not any_ok:
        print("crush calibrate: error: no run succeeded (every evaluation failed): nothing was fitted", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("crush calibrate", main)
