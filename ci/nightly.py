#!/usr/bin/python3
"""crush nightly regression of gauge histories.

Runs the validation decks (sugar continuum MK and classical P-alpha, and the verification set),
compares every gauge history with the reference stored in tests/reference/, and writes a Markdown
report with overlay plots. Exit status 1 on any regression, 0 otherwise.

Tolerances (per gauge, on the x velocity):
  arrival and onset times   |delta| <= 0.5% of the record length  (0.06 us for the 12 us sugar record)
  plateau and peak velocity |delta| <= 1% of the reference plateau (or of max|u| if the plateau is ~0)
  L2 norm of the difference, normalised by that same velocity scale, <= 0.02
usage:
  ci/nightly                                   run everything, compare, report
  ci/nightly --quick                           the short version (the test suite runs it)
  ci/nightly --update-reference --reason "..." store the current results as the references and
                                               record why in tests/reference/CHANGELOG.md
"""
import argparse
import csv
import datetime
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "drivers"))

DECKS = ["inputs/sugar_continuum.yaml", "inputs/sugar_continuum_classic.yaml"] + sorted(
    os.path.join("inputs/verification", f) for f in os.listdir(os.path.join(ROOT, "inputs/verification"))
    if f.endswith(".yaml"))
QUICK = ["inputs/sugar_continuum.yaml", "inputs/verification/sod.yaml", "inputs/verification/ep_piston.yaml"]
REF = os.path.join(ROOT, "tests", "reference")
NSAMPLES = 600


def name_of(deck):
    return os.path.splitext(os.path.basename(deck))[0]


def read_gauges(run):
    with open(os.path.join(run, "gauges.csv")) as f:
        rows = list(csv.reader(f))
    head, data = rows[0], np.array(rows[1:], dtype=float)
    return data[:, 0], {h[:-2]: data[:, 1 + 2 * i] for i, h in enumerate(head[1::2])}


def resample(t, g):
    tt = np.linspace(t[0], t[-1], NSAMPLES)
    return tt, {k: np.interp(tt, t, v) for k, v in g.items()}


def run_deck(exe, deck, out, sets=()):
    cmd = [exe, "run", os.path.join(ROOT, deck), "--out", out, "--quiet", "--force"]
    for s in sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(p.stderr.strip().splitlines()[-1] if p.stderr.strip() else f"exit {p.returncode}")
    return json.load(open(os.path.join(out, "summary.json")))


def compare(name, t, g, summ, ref_t, ref_g, ref_m):
    rows, ok = [], True
    span = ref_t[-1] - ref_t[0]
    for gauge, ru in ref_g.items():
        if gauge not in g:
            rows.append((gauge, "present", "yes", "no", "-", False))
            ok = False
            continue
        rm = ref_m.get(gauge, {})
        cm = summ.get("gauge_metrics", {}).get(gauge, {})
        scale = abs(rm.get("plateau_m_per_s", 0.0)) / 1e4
        if scale < 0.05 * np.max(np.abs(ru)):
            scale = max(np.max(np.abs(ru)), 1e-300)
        for key in ("arrival_us", "onset_us"):
            a, b = rm.get(key), cm.get(key)
            if a is None or b is None:
                continue
            tol = 0.005 * span
            good = abs(a - b) <= tol
            rows.append((gauge, key, f"{a:.4f}", f"{b:.4f}", f"{tol:.4f}", good))
            ok &= good
        for key in ("plateau_m_per_s", "peak_m_per_s"):
            a, b = rm.get(key), cm.get(key)
            if a is None or b is None:
                continue
            tol = 0.01 * scale * 1e4
            good = abs(a - b) <= tol
            rows.append((gauge, key, f"{a:.4g}", f"{b:.4g}", f"{tol:.3g}", good))
            ok &= good
        cur = np.interp(ref_t, t, g[gauge])
        l2 = float(np.sqrt(np.mean((cur - ru) ** 2)) / scale)
        good = l2 <= 0.02
        rows.append((gauge, "L2/scale", "0", f"{l2:.2e}", "2.00e-02", good))
        ok &= good
    return rows, ok


def overlay(png, name, t, g, ref_t, ref_g):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.8))
    for i, (k, ru) in enumerate(ref_g.items()):
        ax.plot(ref_t, ru * 1e4, "-", color=f"C{i}", lw=2.5, alpha=0.35, label=f"{k} reference")
        if k in g:
            ax.plot(t, g[k] * 1e4, "--", color=f"C{i}", lw=1.2, label=f"{k} now")
    ax.set_xlabel("time (us)")
    ax.set_ylabel("x velocity (m/s)")
    ax.set_title(name)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def git_hash():
    try:
        return subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], capture_output=True,
                              text=True).stdout.strip() or "unknown"
    except OSError:
        return "unknown"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--crush", default=os.path.join(ROOT, "build/openmp/crush"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build/nightly"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--update-reference", action="store_true")
    ap.add_argument("--reason", default="")
    ap.add_argument("--plots", action=argparse.BooleanOptionalAction, default=True)
    ap.add_argument("--set", action="append", default=[], help="deck override for every run (to check the check)")
    a = ap.parse_args()
    if a.update_reference and not a.reason.strip():
        print("nightly: --update-reference needs --reason \"why the gauges changed\"", file=sys.stderr)
        return 2
    decks = QUICK if a.quick else DECKS
    os.makedirs(a.out, exist_ok=True)
    report = [f"# crush nightly gauge regression\n", f"{datetime.datetime.now():%Y-%m-%d %H:%M}, commit "
              f"{git_hash()}, {len(decks)} decks{' (quick)' if a.quick else ''}\n"]
    all_ok = True
    for deck in decks:
        name = name_of(deck)
        run = os.path.join(a.out, "runs", name)
        try:
            summ = run_deck(a.crush, deck, run, a.set)
        except RuntimeError as e:
            report.append(f"\n## {name}: FAILED TO RUN\n\n`{e}`\n")
            all_ok = False
            print(f"nightly: {name}: run failed: {e}")
            continue
        t, g = read_gauges(run)
        if a.update_reference:
            rt, rg = resample(t, g)
            with open(os.path.join(REF, f"{name}.gauges.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["time"] + list(rg))
                for i in range(len(rt)):
                    w.writerow([f"{rt[i]:.10g}"] + [f"{rg[k][i]:.10g}" for k in rg])
            json.dump(summ.get("gauge_metrics", {}), open(os.path.join(REF, f"{name}.metrics.json"), "w"), indent=1)
            print(f"nightly: {name}: reference updated")
            continue
        ref_csv = os.path.join(REF, f"{name}.gauges.csv")
        if not os.path.exists(ref_csv):
            report.append(f"\n## {name}: NO REFERENCE\n\nrun `ci/nightly --update-reference --reason ...`\n")
            all_ok = False
            continue
        data = np.loadtxt(ref_csv, delimiter=",", skiprows=1, ndmin=2)
        heads = open(ref_csv).readline().strip().split(",")[1:]
        ref_t, ref_g = data[:, 0], {h: data[:, 1 + i] for i, h in enumerate(heads)}
        ref_m = json.load(open(os.path.join(REF, f"{name}.metrics.json")))
        rows, ok = compare(name, t, g, summ, ref_t, ref_g, ref_m)
        all_ok &= ok
        status = "ok" if ok else "REGRESSION"
        print(f"nightly: {name}: {status}")
        report.append(f"\n## {name}: {status}\n\n| gauge | metric | reference | now | tolerance | |\n|---|---|---|---|---|---|\n")
        for r in rows:
            report.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {'ok' if r[5] else '**FAIL**'} |\n")
        if a.plots:
            png = os.path.join(a.out, f"{name}.png")
            overlay(png, name, t, g, ref_t, ref_g)
            report.append(f"\n![{name}]({os.path.basename(png)})\n")
    if a.update_reference:
        with open(os.path.join(REF, "CHANGELOG.md"), "a") as f:
            f.write(f"- {datetime.date.today()} commit {git_hash()} ({'quick set' if a.quick else 'all decks'}): "
                    f"{a.reason.strip()}\n")
        print("nightly: references updated; reason recorded in tests/reference/CHANGELOG.md")
        return 0
    open(os.path.join(a.out, "report.md"), "w").write("".join(report))
    print(f"nightly: report {os.path.join(a.out, 'report.md')}: {'all ok' if all_ok else 'REGRESSIONS'}")
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())
