#!/usr/bin/env python3
"""crush extract: continuum (MK + strength) parameters from a mesoscale run, and the continuum run
with them against the mesoscale ensemble.

usage: crush extract MESO_RUN [--ensemble RUN ...] [--slabs N] [--continuum DECK] [--out DIR]

MESO_RUN: a mesoscale run directory with snapshots through the compaction (e.g. the deck with
output.snapshot_times every 0.1 us; `bash ci/extract.sh` makes one). The packed layer (the body
group with many bodies in summary.json) is cut into N Lagrangian slabs by the grains' initial
centroids; the window between consecutive slab centroids moves with the material. Per window and
snapshot: its strain (1 - L/L0), solid fraction (grain area over the window's area less any
non-grain zone in it), bulk pressure and longitudinal stress (area averages, voids carrying
zero), deviatoric part s = sigma_xx + P, and the grains' mean pressure P_s and specific volume V_s.

Fits (every window, every loading snapshot):
  - MK compaction law P_s V_s = P_ref v_ref - P_c v_ref ln((1 - phi)/(1 - phi0)) (phi0 = chi_ref
    the initial solid fraction, P_ref = 1e-6 Mbar, v_ref = 1/rho_s): P_c by linear least squares;
  - Y(P): Y_eff = (3/2)|s| against P_bulk, fitted with the continuum deck's pressure_sigmoid
    a + b / (1 + exp(-(P - c)/d)) (scipy curve_fit; bounds keep it physical);
  - G: the effective modulus of the bed, (3/4) d|s|/d(strain) over the first loading (|s| below a
    third of its largest value): uniaxial strain gives s_xx = -(4/3) G eps while elastic.
Then runs the continuum deck (default inputs/sugar_continuum.yaml) with the grains' EOS, chi_ref =
phi0 (the same mass as the mesoscale specimen) and the extracted P_c, G, Y(P), and compares its
gauges with the mesoscale ensemble's (mean and spread of each gauge over the runs given, on time
from impact): extract.json, extract_fit.png, extract_gauges.png in OUT.
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys

import h5py
import numpy as np
import yaml
if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import check_snapshot  # noqa: E402

P_REF = 1.0e-6


def die(msg):
    print(f"crush extract: error: {msg}", file=sys.stderr)
    sys.exit(2)


def load_snapshots(run):
    files = sorted(glob.glob(os.path.join(run, "snap_*.h5")))
    if len(files) < 4:
        die(f"{run}: needs snapshots through the compaction (found {len(files)}); run the deck with "
            "output.snapshot_times every ~0.1 us (bash ci/extract.sh does)")
    snaps = []
    for f in files:
        with h5py.File(f, "r") as h:
            need = ("coordinates", "connectivity", "body", "p", "s_xx", "sigma_xx", "rho", "q", "time")
            miss = [k for k in need if k not in h]
            if miss:
                die(f"{f}: lacks {', '.join(miss)} (a crush snapshot of this version has them)")
            check_snapshot(h, f, "crush extract")
            xy = h["coordinates"][()]
            cn = h["connectivity"][()]
            x, y = xy[cn, 0], xy[cn, 1]
            area = 0.5 * np.abs(np.sum(x * np.roll(y, -1, 1) - np.roll(x, -1, 1) * y, axis=1))
            snaps.append(dict(t=float(h["time"][0]), cx=x.mean(1), cy=y.mean(1), area=area, body=h["body"][()].astype(int),
                              p=h["p"][()], q=h["q"][()], sxx=h["s_xx"][()], sig=h["sigma_xx"][()], rho=h["rho"][()]))
    return sorted(snaps, key=lambda s: s["t"])


def packed_group(run):
    try:
        s = json.load(open(os.path.join(run, "summary.json")))
    except (OSError, ValueError) as e:
        die(f"{run}: no summary.json ({e})")
    groups = [(k, v) for k, v in (s.get("bodies") or {}).items() if v.get("count", 0) > 1]
    if not groups:
        die(f"{run}: no packed layer (a body group with more than one body) in summary.json")
    k, v = max(groups, key=lambda kv: kv[1]["count"])
    return k, v["first"], v["last"], s.get("analysis_time_zero", 0.0)


def windows(snaps, first, last, nslab, width):
    s0 = snaps[0]
    g0 = (s0["body"] >= first) & (s0["body"] <= last)
    nb = last - first + 1
    # each grain's initial area-weighted centroid; slabs by initial position (equal grain counts)
    b0 = s0["body"][g0] - first
    ax = np.bincount(b0, weights=s0["area"][g0] * s0["cx"][g0], minlength=nb)
    aa = np.bincount(b0, weights=s0["area"][g0], minlength=nb)
    c0 = ax / np.maximum(aa, 1e-300)
    order = np.argsort(c0)
    slab_of = np.empty(nb, dtype=int)
    slab_of[order] = np.minimum((np.arange(nb) * nslab) // nb, nslab - 1)
    rows = []
    L0 = None
    for s in snaps:
        g = (s["body"] >= first) & (s["body"] <= last)
        b = s["body"][g] - first
        bx = np.bincount(b, weights=s["area"][g] * s["cx"][g], minlength=nb)
        ba = np.bincount(b, weights=s["area"][g], minlength=nb)
        X = np.bincount(slab_of, weights=bx, minlength=nslab) / np.maximum(
            np.bincount(slab_of, weights=ba, minlength=nslab), 1e-300)
        L = np.diff(X)
        if L0 is None:
            L0 = L.copy()
        for k in range(nslab - 1):
            inw = (s["cx"] >= X[k]) & (s["cx"] < X[k + 1])
            # other bodies inside the specimen's width (the face or the backing entering the window;
            # not the side walls, which lie outside 0 < y < width)
            gw, ow = inw & g, inw & ~g & (s["cy"] > 0.0) & (s["cy"] < width)
            Ag, Ao = s["area"][gw].sum(), s["area"][ow].sum()
            rows.append(dict(t=s["t"], k=k, L=L[k], Ag=Ag, Ao=Ao, sums=dict(
                pA=(s["p"][gw] * s["area"][gw]).sum(), qA=(s["q"][gw] * s["area"][gw]).sum(),
                sigA=(s["sig"][gw] * s["area"][gw]).sum(), rhoA=(s["rho"][gw] * s["area"][gw]).sum())))
    return rows, L0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--ensemble", nargs="*", default=[], help="mesoscale runs whose gauges make the ensemble "
                    "(default: the run itself)")
    ap.add_argument("--slabs", type=int, default=9)
    ap.add_argument("--continuum", default=None, help="continuum deck (default inputs/sugar_continuum.yaml)")
    ap.add_argument("--crush", default=os.environ.get("CRUSH_EXE", "crush"))
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    # the shipped inputs: <repo>/inputs in the source tree, PREFIX/share/crush/inputs installed
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    if not os.path.isdir(a.run):
        die(f"{a.run}: not a run directory")
    if not 3 <= a.slabs <= 200:
        die(f"--slabs {a.slabs}: between 3 and 200")
    # every ensemble run must be there and completed: one that is missing would shrink the ensemble
    # without a word (its spread computed from fewer packings than extract.json lists)
    for r in a.ensemble:
        if not (os.path.isfile(os.path.join(r, "gauges.csv")) and os.path.isfile(os.path.join(r, "summary.json"))):
            die(f"--ensemble {r}: not a crush run directory (no gauges.csv and summary.json); every run named must exist")
    out = a.out or os.path.join(a.run, "extract")
    try:
        deck = yaml.safe_load(open(os.path.join(a.run, "deck_effective.yaml")))
    except (OSError, yaml.YAMLError) as e:
        die(f"{a.run}: not a crush run directory (no readable deck_effective.yaml: {e})")
    layer, first, last, tz = packed_group(a.run)
    try:
        width = float(deck["mesh"]["layers"]["width"])
        stack = {e["name"]: e for e in deck["mesh"]["layers"]["stack"]}
        grain_mat = deck["regions"][stack[layer]["region"]]["material"]
        gm = deck["materials"][grain_mat]
        rho_s = float(gm["eos"]["mie_gruneisen"]["rho0"])
    except (KeyError, TypeError, ValueError) as e:
        die(f"{a.run}: the run's deck is not a mesh.layers deck with a packed layer of Mie-Grueneisen grains ({e!r})")
    snaps = load_snapshots(a.run)
    # OUT is crush's: a non-empty directory without the marker is the user's and is not written into
    marker = os.path.join(out, ".crush_extract")
    if os.path.isdir(out) and os.listdir(out) and not os.path.exists(marker):
        die(f"{out} exists, is not empty and is not an extraction crush wrote: choose another --out")
    if os.path.exists(out) and not os.path.isdir(out):
        die(f"{out} exists and is not a directory")
    os.makedirs(out, exist_ok=True)
    open(marker, "w").write(os.path.abspath(a.run) + "\n")
    print(f"crush extract: {len(snaps)} snapshots ({snaps[0]['t']:.2f}-{snaps[-1]['t']:.2f} us), packed layer "
          f"'{layer}' ({last - first + 1} grains), {a.slabs} slabs", flush=True)
    rows, L0 = windows(snaps, first, last, a.slabs, width)
    pts = []
    for r in rows:
        avail = r["L"] * width - r["Ao"]
        if avail <= 0 or r["Ag"] <= 0:
            continue
        eps = 1.0 - r["L"] / L0[r["k"]]
        phi = r["Ag"] / avail
        P = r["sums"]["pA"] / avail
        sig = r["sums"]["sigA"] / avail + r["sums"]["qA"] / avail  # without the viscosity
        Ps = r["sums"]["pA"] / r["Ag"]
        Vs = r["Ag"] / r["sums"]["rhoA"]
        pts.append(dict(t=r["t"], k=r["k"], eps=eps, phi=phi, P=P, s=sig + P, PsVs=Ps * Vs))
    phi0 = float(np.mean([p["phi"] for p in pts if p["t"] == snaps[0]["t"]]))
    # loading states; a window's solid fraction from areas can reach 1 within round-off of the
    # binning (grains cut by its ends): those say nothing about the compaction law
    load = [p for p in pts if p["eps"] > 0.002 and phi0 + 0.002 < p["phi"] < 0.995 and p["P"] > 0]
    print(f"crush extract: initial solid fraction {phi0:.4f}; solid fraction of the windows "
          f"{min(p['phi'] for p in pts):.3f}-{max(p['phi'] for p in pts):.3f}", flush=True)
    if len(load) < 5:
        die(f"{a.run}: only {len(load)} loading states in the snapshots: the compaction wave must cross the specimen "
            "within them")
    v_ref = 1.0 / rho_s
    # MK's equilibrium solid fraction for the grains' P_s V_s, phi_eq = 1 - (1 - phi0) exp(-(P_s V_s -
    # P_ref v_ref)/(P_c v_ref)), fitted to the windows' solid fraction in log P_c (the direction the
    # continuum solve uses: the state gives P_s V_s, the law gives chi; a fit of P_s V_s against
    # -ln(1 - phi) instead is dominated by the few states nearest full density)
    from scipy.optimize import least_squares
    ph_l = np.array([p["phi"] for p in load])
    y = np.array([p["PsVs"] for p in load]) - P_REF * v_ref

    def phi_eq(pc):
        return 1.0 - (1.0 - phi0) * np.exp(-np.maximum(y, 0.0) / (pc * v_ref))
    fit = least_squares(lambda lp: phi_eq(10.0 ** lp[0]) - ph_l, [math.log10(1.18e-3)], bounds=([-6], [0]))
    Pc = float(10.0 ** fit.x[0])
    resid = phi_eq(Pc) - ph_l
    r2 = 1.0 - float(resid @ resid) / float(((ph_l - ph_l.mean()) ** 2).sum())
    rms_phi = float(np.sqrt(np.mean(resid ** 2)))
    # Y(P): (3/2)|s| against P (loading states)
    P = np.array([p["P"] for p in load])
    Y = 1.5 * np.abs(np.array([p["s"] for p in load]))
    from scipy.optimize import curve_fit

    def sig(Pp, a0, b0, c0, d0):
        return a0 + b0 / (1.0 + np.exp(-(Pp - c0) / d0))
    # (fitted in kbar, where every quantity is of order one; a sigmoid that fits worse than the
    # constant median -- flat data -- gives way to the constant)
    Pk, Yk = P * 1e3, Y * 1e3
    ya, yb, yc, yd = float(np.median(Y)), 0.0, float(np.median(P)), 1e-4
    try:
        p0 = [max(Yk.min(), 0.0), max(Yk.max() - Yk.min(), 1e-3), float(np.median(Pk)), max(Pk.std(), 1e-3)]
        (fa, fb, fc, fd), _ = curve_fit(sig, Pk, Yk, p0=p0, bounds=([0, 0, 0, 1e-4], [1e3, 1e3, 1e3, 1e3]), maxfev=20000)
        if np.sqrt(np.mean((sig(Pk, fa, fb, fc, fd) - Yk) ** 2)) <= np.sqrt(np.mean((Yk - np.median(Yk)) ** 2)):
            ya, yb, yc, yd = fa * 1e-3, fb * 1e-3, fc * 1e-3, fd * 1e-3
    except (RuntimeError, ValueError):
        pass
    # G: the first loading, |s| below a third of its largest
    e = np.array([p["eps"] for p in load])
    sabs = np.abs(np.array([p["s"] for p in load]))
    early = sabs < sabs.max() / 3.0
    G = float(0.75 * (e[early] @ sabs[early]) / (e[early] @ e[early])) if early.sum() >= 3 else float("nan")
    print(f"crush extract: chi_ref (initial solid fraction) {phi0:.4f}; P_c {Pc:.4g} Mbar (R^2 {r2:.3f}, rms {rms_phi:.3f} in phi, {len(load)} "
          f"states); G_eff {G:.4g} Mbar; Y(P) a {ya:.3g} b {yb:.3g} c {yc:.3g} d {yd:.3g} Mbar", flush=True)
    # ---- the continuum run with them ----
    cdeck = a.continuum or os.path.join(root, "inputs", "sugar_continuum.yaml")
    eos = gm["eos"]["mie_gruneisen"]
    sets = {"materials.sugar.eos.mie_gruneisen.rho0": rho_s, "materials.sugar.eos.mie_gruneisen.c0": eos["c0"],
            "materials.sugar.eos.mie_gruneisen.s": eos.get("s", 2.0),
            "materials.sugar.eos.mie_gruneisen.gamma0": eos["gamma0"],
            "materials.sugar.porous.menikoff_kober.P_c": Pc, "materials.sugar.porous.menikoff_kober.chi_ref": phi0,
            "materials.sugar.strength.shear_modulus": G if math.isfinite(G) and G > 0 else 0.1,
            "materials.sugar.strength.yield": f"{{pressure_sigmoid: {{a: {ya!r}, b: {yb!r}, c: {yc!r}, d: {yd!r}}}}}"}
    runs = {}
    for name, st in (("extracted", sets), ("paper", {})):
        d = os.path.join(out, f"continuum_{name}")
        cmd = [a.crush, "run", cdeck, "--out", d, "--quiet"]
        for k, v in st.items():
            cmd += ["--set", f"{k}={v}"]
        pr = subprocess.run(cmd, capture_output=True, text=True)
        if pr.returncode != 0:
            die(f"the continuum run ({name}) failed: {pr.stderr.strip().splitlines()[-1] if pr.stderr.strip() else pr.returncode}")
        runs[name] = d
    # ---- the mesoscale ensemble's gauges on time from impact ----
    ens = a.ensemble or [a.run]
    tgrid = np.arange(0.0, 12.0, 0.01)
    gauges = {}
    for gname in ("input", "transmitted", "input_line", "transmitted_line"):
        curves = []
        for r in ens:
            try:
                g = np.genfromtxt(os.path.join(r, "gauges.csv"), delimiter=",", names=True)
                t0 = json.load(open(os.path.join(r, "summary.json"))).get("analysis_time_zero", 0.0)
            except (OSError, ValueError):
                continue
            col = f"{gname}_u"
            if col in g.dtype.names:
                tt = g["time"] - t0
                m = tgrid <= tt[-1]
                c = np.full(tgrid.size, np.nan)
                c[m] = np.interp(tgrid[m], tt, g[col])
                curves.append(c)
        if curves:
            C = np.array(curves)
            gauges[gname] = dict(mean=np.nanmean(C, 0), std=np.nanstd(C, 0), n=len(curves))
    cont = {}
    for name, d in runs.items():
        g = np.genfromtxt(os.path.join(d, "gauges.csv"), delimiter=",", names=True)
        cont[name] = {k: np.interp(tgrid, g["time"], g[f"{k}_u"]) for k in ("input", "transmitted")}
    comp = {}
    for k in ("input", "transmitted"):
        ref = gauges.get(f"{k}_line") or gauges.get(k)
        if ref is None:
            continue
        m = np.isfinite(ref["mean"])
        for name in cont:
            diff = cont[name][k][m] - ref["mean"][m]
            comp.setdefault(k, {})[name] = dict(rms_m_per_s=float(np.sqrt(np.mean(diff ** 2)) * 1e4))
        comp[k]["ensemble_spread_rms_m_per_s"] = float(np.sqrt(np.nanmean(ref["std"][m] ** 2)) * 1e4)
    summ = {name: json.load(open(os.path.join(d, "summary.json")))["gauge_metrics"] for name, d in runs.items()}
    res = dict(meso_run=os.path.abspath(a.run), ensemble=[os.path.abspath(r) for r in ens], slabs=a.slabs,
               states_used=len(load), extracted=dict(chi_ref=phi0, P_c_Mbar=Pc, P_c_fit_R2=r2, P_c_fit_rms_solid_fraction=rms_phi, P_ref_Mbar=P_REF,
                                                       v_ref=v_ref, G_eff_Mbar=G,
                                                       yield_pressure_sigmoid=dict(a=ya, b=yb, c=yc, d=yd)),
               paper=dict(chi_ref=0.65, P_c_Mbar=1.18e-3, G_Mbar=0.1, yield_pressure_sigmoid=dict(a=0.0, b=0.132, c=1.9e-3, d=1e-4)),
               continuum_runs=runs, continuum_metrics=summ, gauge_difference_to_ensemble=comp)
    json.dump(res, open(os.path.join(out, "extract.json"), "w"), indent=1)
    # ---- pictures ----
    from crush_tools.common import plt
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    ph = np.array([p["phi"] for p in load])
    ax[0].plot(ph, [p["PsVs"] * 1e3 for p in load], ".", ms=3, alpha=0.5, label="mesoscale windows")
    pg = np.linspace(phi0, min(0.995, ph.max() + 0.01), 200)
    ax[0].plot(pg, (P_REF * v_ref - Pc * v_ref * np.log((1 - pg) / (1 - phi0))) * 1e3, "r-", label=f"MK fit P_c = {Pc:.3g}")
    ax[0].plot(pg, (P_REF * v_ref - 1.18e-3 * v_ref * np.log((1 - pg) / (1 - phi0))) * 1e3, "k--", label="P_c = 1.18e-3 (paper)")
    ax[0].set_xlabel("solid fraction")
    ax[0].set_ylabel("P_s V_s (1e-3 Mbar cm^3/g)")
    ax[0].legend(fontsize=8)
    ax[0].set_title("compaction path", fontsize=10)
    pp = np.linspace(0, P.max() * 1.05, 200)
    ax[1].plot(P * 1e3, Y * 1e3, ".", ms=3, alpha=0.5, label="(3/2)|s| of the windows")
    ax[1].plot(pp * 1e3, sig(pp, ya, yb, yc, yd) * 1e3, "r-", label="fitted Y(P)")
    ax[1].plot(pp * 1e3, sig(pp, 0.0, 0.132, 1.9e-3, 1e-4) * 1e3, "k--", label="paper Y(P) (b = 0.132)")
    ax[1].set_ylim(0, max(Y.max() * 1.5, 1e-6) * 1e3)
    ax[1].set_xlabel("bulk pressure (kbar = 1e-3 Mbar)")
    ax[1].set_ylabel("effective yield (1e-3 Mbar)")
    ax[1].legend(fontsize=8)
    ax[1].set_title("deviatoric response", fontsize=10)
    ax[2].plot(e, sabs * 1e3, ".", ms=3, alpha=0.5)
    if math.isfinite(G):
        ee = np.linspace(0, e.max(), 50)
        ax[2].plot(ee, 4.0 / 3.0 * G * ee * 1e3, "r-", label=f"(4/3) G_eff eps, G_eff = {G:.3g}")
        ax[2].legend(fontsize=8)
    ax[2].set_xlabel("window strain")
    ax[2].set_ylabel("|s| (1e-3 Mbar)")
    ax[2].set_title("effective stiffness", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "extract_fit.png"), dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(8.5, 4.8))
    for k, c in (("input", "tab:blue"), ("transmitted", "tab:red")):
        ref = gauges.get(f"{k}_line")
        if ref is not None:
            ax.fill_between(tgrid, (ref["mean"] - ref["std"]) * 1e4, (ref["mean"] + ref["std"]) * 1e4, color=c, alpha=0.2)
            ax.plot(tgrid, ref["mean"] * 1e4, color=c, lw=1.5, label=f"{k}: mesoscale ensemble ({ref['n']} packings, line gauge, mean +- 1 sd)")
        ax.plot(tgrid, cont["extracted"][k] * 1e4, color=c, ls="--", lw=1.2, label=f"{k}: continuum, extracted parameters")
        ax.plot(tgrid, cont["paper"][k] * 1e4, color=c, ls=":", lw=1.2, label=f"{k}: continuum, the paper's (65% TMD)")
    ax.set_xlabel("time from impact (us)")
    ax.set_ylabel("particle velocity (m/s)")
    ax.set_xlim(0, 12)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title("mesoscale -> continuum: gauges", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "extract_gauges.png"), dpi=110)
    plt.close(fig)
    for k, v in comp.items():
        print(f"crush extract: {k}: rms difference to the ensemble mean: extracted {v['extracted']['rms_m_per_s']:.1f} m/s, "
              f"paper {v['paper']['rms_m_per_s']:.1f} m/s (ensemble spread {v['ensemble_spread_rms_m_per_s']:.1f} m/s)")
    for name in summ:
        m = summ[name].get("transmitted", {})
        print(f"crush extract: continuum ({name}): transmitted arrival {m.get('arrival_us')}, onset {m.get('onset_us')}, "
              f"plateau {m.get('plateau_m_per_s')}")
    print(f"crush extract: {os.path.join(out, 'extract.json')}, extract_fit.png, extract_gauges.png")
    return 0


if __name__ == "__main__":
    from crush_tools.common import run_main
    run_main("crush extract", main)
