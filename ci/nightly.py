#!/usr/bin/python3
"""crush nightly regression of gauge histories.

Runs the validation decks (sugar continuum MK and classical P-alpha, and the verification set),
compares every gauge history with the reference stored in tests/data/reference/, and writes a Markdown
report with overlay plots. Exit status 1 on any regression, 0 otherwise.

Tolerances (per gauge, on the x velocity):
  arrival and onset times   |delta| <= 0.5% of the record length  (0.06 us for the 12 us sugar record)
  plateau and peak velocity |delta| <= 1% of the reference plateau (or of max|u| if the plateau is ~0)
  L2 norm of the difference, normalised by that same velocity scale, <= 0.02
or, where larger, twice what round-off alone does to that metric: when a reference is stored,
the deck also runs four times with hydro.cfl moved by 1 and 2 ulp up and down (every time step
then differs in its last bits), and the largest change of each metric goes into the reference as its
round-off spread. The well-posed decks spread by ~1e-12; the sugar decks' late transients move by
up to a few per cent (the classical P-alpha case most), and a guard tighter than that would flag
every round-off-level change. Metrics that round-off decides outright are listed in UNGUARDED
(reported, not failed on).
usage:
  ci/nightly                                   run everything, compare, report
  ci/nightly --quick                           the short version (the test suite runs it)
  ci/nightly --update-reference --reason "..." store the current results as the references and
                                               record why in tests/data/reference/CHANGELOG.md
"""
import argparse
import csv
import datetime
import json
import math
import os
import re
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

DECKS = ["inputs/sugar_continuum.yaml", "inputs/sugar_continuum_classic.yaml", "inputs/sugar_continuum_relaxed.yaml"] + sorted(
    os.path.join("inputs/verification", f) for f in os.listdir(os.path.join(ROOT, "inputs/verification"))
    if f.endswith(".yaml"))
DECKS.append("inputs/sugar_mesoscale.yaml")  # one packing (seed 1), to 9.5 us (DECK_SETS)
QUICK = ["inputs/sugar_continuum.yaml", "inputs/verification/sod.yaml", "inputs/verification/ep_piston.yaml"]
# Deck-specific overrides of every run of that deck (its reference, its round-off twins, the check)
DECK_SETS = {"sugar_mesoscale": ["time.end=9.5", "output.snapshot_times=[9.5]"]}  # past the transmitted plateau window; one snapshot
REF = os.path.join(ROOT, "tests", "data", "reference")
NSAMPLES = 600
# Metrics that round-off decides, so the nightly reports them but does not fail on them. The
# classical P-alpha sugar case's transmitted wave either has a dip just after its arrival or not,
# depending on the last bits (one ulp of the flyer velocity moves its onset 6.45 -> 5.96 us and its
# plateau 157.4 -> 140.8 m/s, L2/scale 5.9e-2); the cfl twins do not always find the other branch.
# Its arrival and peak stay guarded, and so does the input gauge.
UNGUARDED = {"sugar_continuum_classic": {"transmitted": ("onset_us", "plateau_m_per_s", "L2/scale")}}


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
    cmd = [exe, "run", os.path.join(ROOT, deck), "--out", out, "--quiet"]
    for s in DECK_SETS.get(name_of(deck), []) + list(sets):
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(p.stderr.strip().splitlines()[-1] if p.stderr.strip() else f"exit {p.returncode}")
    return json.load(open(os.path.join(out, "summary.json")))


def velocity_scale(metrics, u):
    """The scale of a gauge's tolerances: its plateau (cm/us), or max|u| where the plateau is ~0."""
    scale = abs(metrics.get("plateau_m_per_s", 0.0)) / 1e4
    if scale < 0.05 * np.max(np.abs(u)):
        scale = max(np.max(np.abs(u)), 1e-300)
    return scale


def compare(name, t, g, summ, ref_t, ref_g, ref_m):
    rows, ok = [], True
    span = ref_t[-1] - ref_t[0]
    for gauge, ru in ref_g.items():
        if gauge not in g:
            rows.append((gauge, "present", "yes", "no", "-", False))
            ok = False
            continue
        rm = ref_m.get(gauge, {})
        free = UNGUARDED.get(name, {}).get(gauge, ())
        ro = rm.get("roundoff", {})  # what one ulp of round-off does to each metric
        cm = summ.get("gauge_metrics", {}).get(gauge, {})
        scale = velocity_scale(rm, ru)
        for key in ("arrival_us", "onset_us"):
            a, b = rm.get(key), cm.get(key)
            if a is None or b is None:
                continue
            tol = max(0.005 * span, 2.0 * ro.get(key, 0.0))
            good = abs(a - b) <= tol or key in free
            rows.append((gauge, key, f"{a:.4f}", f"{b:.4f}", "not guarded" if key in free else f"{tol:.4f}", good))
            ok &= good
        for key in ("plateau_m_per_s", "peak_m_per_s"):
            a, b = rm.get(key), cm.get(key)
            if a is None or b is None:
                continue
            tol = max(0.01 * scale * 1e4, 2.0 * ro.get(key, 0.0))
            good = abs(a - b) <= tol or key in free
            rows.append((gauge, key, f"{a:.4g}", f"{b:.4g}", "not guarded" if key in free else f"{tol:.3g}", good))
            ok &= good
        cur = np.interp(ref_t, t, g[gauge])
        l2 = float(np.sqrt(np.mean((cur - ru) ** 2)) / scale)
        tol = max(0.02, 2.0 * ro.get("L2/scale", 0.0))
        good = l2 <= tol or "L2/scale" in free
        rows.append((gauge, "L2/scale", "0", f"{l2:.2e}", "not guarded" if "L2/scale" in free else f"{tol:.2e}", good))
        ok &= good
    return rows, ok


def roundoff_spread(exe, deck, run, sets, summ, t, g):
    """Per gauge and metric: the largest change that 1 or 2 ulp of hydro.cfl make (four twin runs)."""
    text = open(os.path.join(run, "deck_effective.yaml")).read()
    m = re.search(r"\bcfl:\s*([0-9.eE+-]+)", text)
    cfl = float(m.group(1)) if m else 0.6  # the schema's default
    rt, rg = resample(t, g)
    spread = {k: {} for k in g}
    up, down = math.nextafter(cfl, math.inf), math.nextafter(cfl, 0.0)
    for twin in (up, down, math.nextafter(up, math.inf), math.nextafter(down, 0.0)):
        out = run + ".roundoff"
        ts = run_deck(exe, deck, out, list(sets) + [f"hydro.cfl={twin!r}"])
        tt, tg = read_gauges(out)
        for k, ref in rg.items():
            rm, cm = summ.get("gauge_metrics", {}).get(k, {}), ts.get("gauge_metrics", {}).get(k, {})
            scale = velocity_scale(rm, ref)
            d = {"L2/scale": float(np.sqrt(np.mean((np.interp(rt, tt, tg[k]) - ref) ** 2)) / scale)}
            for key in ("arrival_us", "onset_us", "plateau_m_per_s", "peak_m_per_s"):
                if rm.get(key) is not None and cm.get(key) is not None:
                    d[key] = abs(rm[key] - cm[key])
            for key, v in d.items():
                spread[k][key] = max(spread[k].get(key, 0.0), v)
    return spread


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
    ap.add_argument("--deck", action="append", default=[], help="only this deck (its name; repeatable)")
    ap.add_argument("--check-references", action="store_true",
                    help="run nothing: exit 1 naming every deck of the nightly without a stored reference")
    a = ap.parse_args()
    if a.check_references:
        missing = [name_of(d) for d in DECKS
                   if not all(os.path.isfile(os.path.join(REF, f"{name_of(d)}.{x}")) for x in ("gauges.csv", "metrics.json"))]
        for m in missing:
            print(f"nightly: {m}: no reference in tests/data/reference/ (ci/nightly --deck {m} --update-reference --reason ...)")
        print(f"nightly: {len(DECKS) - len(missing)} of {len(DECKS)} decks have references")
        return 1 if missing else 0
    if a.update_reference and not a.reason.strip():
        print("nightly: --update-reference needs --reason \"why the gauges changed\"", file=sys.stderr)
        return 2
    decks = QUICK if a.quick else DECKS
    if a.deck:
        decks = [d for d in DECKS if name_of(d) in a.deck]
        if len(decks) != len(set(a.deck)):
            print(f"nightly: unknown deck in {a.deck}; known: {[name_of(d) for d in DECKS]}", file=sys.stderr)
            return 2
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
            metrics = summ.get("gauge_metrics", {})
            spread = roundoff_spread(a.crush, deck, run, a.set, summ, t, g)
            for k, v in spread.items():
                metrics.setdefault(k, {})["roundoff"] = v
            json.dump(metrics, open(os.path.join(REF, f"{name}.metrics.json"), "w"), indent=1)
            worst = max((v.get("L2/scale", 0.0) for v in spread.values()), default=0.0)
            print(f"nightly: {name}: reference updated (round-off spread: L2/scale up to {worst:.1e})")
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
            which = (", ".join(a.deck) + " only") if a.deck else ("quick set" if a.quick else "all decks")
            f.write(f"- {datetime.date.today()} commit {git_hash()} ({which}): "
                    f"{a.reason.strip()}\n")
        print("nightly: references updated; reason recorded in tests/data/reference/CHANGELOG.md")
        return 0
    open(os.path.join(a.out, "report.md"), "w").write("".join(report))
    print(f"nightly: report {os.path.join(a.out, 'report.md')}: {'all ok' if all_ok else 'REGRESSIONS'}")
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())
