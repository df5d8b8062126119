#!/usr/bin/env python3
"""Pictures of a calibration (tools/crush_tools/calibrate.py): the fitted gauges against the history targets,
the fitted metrics against their targets, the objective along each parameter and the 2-D contour
of the two most correlated ones."""
import os
import warnings

import sys
if __name__ == "__main__" and not __package__:  # run as a file: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from crush_tools.common import plt  # noqa: E402
import numpy as np  # noqa: E402


def _span(th, s, lo, hi, n):
    half = 3.0 * s if np.isfinite(s) and 0 < s < (hi - lo) / 2 else (hi - lo) / 2
    a, b = max(lo, th - half), min(hi, th + half)
    if b - a < 1e-12:
        a, b = lo, hi
    return np.linspace(a, b, n)


def plot_all(model, spec, out, th, an, lo, hi, fun, keys, short):
    start = model.scaled([p["start"] for p in spec.params])
    best_run, start_run = model.run(th, "eval"), model.run(np.clip(start, lo, hi), "eval")
    hist = [t for t in spec.targets if t["kind"] == "history"]
    if hist:
        fig, axs = plt.subplots(len(hist), 1, figsize=(8, 3.2 * len(hist)), squeeze=False)
        for ax, t in zip(axs[:, 0], hist):
            i = spec.targets.index(t)
            ax.errorbar(t["t"], t["v"] * 1e4, yerr=t["sigma"] * 1e4, fmt=".", ms=3, color="0.5", alpha=0.6,
                        label=f"target ({os.path.basename(t['file'])})")
            for run, lab, c in ((start_run, "start", "tab:orange"), (best_run, "best fit", "tab:blue")):
                v = run["values"][i]
                if v is not None:
                    ax.plot(t["t"], v * 1e4, color=c, lw=1.5, label=lab)
            ax.set_xlabel("time (us)")
            ax.set_ylabel(f"{t['gauge']} u (m/s)")
            ax.legend(fontsize=8)
            ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "fit_gauges.png"), dpi=110)
        plt.close(fig)
    mets = [t for t in spec.targets if t["kind"] != "history"]
    if mets:
        fig, ax = plt.subplots(figsize=(8, 0.6 + 0.5 * len(mets)))
        for k, t in enumerate(mets):
            i = spec.targets.index(t)
            ax.errorbar([0.0], [k], xerr=[[1.0], [1.0]], fmt="o", color="k", label="target +- 1 sigma" if k == 0 else None)
            for run, lab, c, m in ((start_run, "start", "tab:orange", "s"), (best_run, "best fit", "tab:blue", "D")):
                v = run["values"][i]
                if v is not None:
                    ax.plot([(v - t["value"]) / t["sigma"]], [k], m, color=c, label=lab if k == 0 else None)
        ax.set_yticks(range(len(mets)))
        ax.set_yticklabels([t["name"] for t in mets], fontsize=8)
        ax.set_xlabel("(model - target) / sigma")
        ax.axvline(0, color="k", lw=0.5)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "fit_metrics.png"), dpi=110)
        plt.close(fig)
    if not spec.profiles:
        return
    n = spec.profile_points
    cost = lambda p: float(np.sum(fun(p) ** 2))  # noqa: E731
    for i, k in enumerate(keys):
        xs = _span(th[i], an["th_std_cond"][i], lo[i], hi[i], n)
        pts = []
        for x in xs:
            p = np.array(th, dtype=float)
            p[i] = x
            pts.append(p)
        model.batch(pts, "profile", f"profile {short[i]}")
        c = [cost(p) for p in pts]
        fig, ax = plt.subplots(figsize=(5.5, 3.6))
        nat = [model.natural(p)[i] for p in pts]
        ax.plot(nat, c, "o-")
        ax.axvline(model.natural(th)[i], color="tab:blue", ls=":", label="best")
        ax.axhline(cost(th) + 1.0, color="0.5", ls="--", lw=0.8, label="chi2_min + 1")
        if spec.params[i]["scale"] == "log":
            ax.set_xscale("log")
        ax.set_xlabel(k)
        ax.set_ylabel("chi2")
        ax.set_title(f"profile of the objective along {short[i]}", fontsize=9)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"profile_{short[i].replace('.', '_')}.png"), dpi=110)
        plt.close(fig)
    if len(keys) >= 2:
        # the most correlated pair, from the covariance within the determined subspace (the
        # marginal one is infinite for a parameter in an undetermined direction)
        sc = np.array(an["std_cond"])
        with np.errstate(invalid="ignore", divide="ignore"):
            corr = np.array(an["C"]) / np.outer(sc, sc)
        corr = np.nan_to_num(corr)
        np.fill_diagonal(corr, 0.0)
        i, j = np.unravel_index(np.argmax(np.abs(corr)), corr.shape)
        if i == j:
            i, j = 0, 1
        an_corr = corr[i][j]
        m = min(n, 7)
        xi = _span(th[i], an["th_std_cond"][i], lo[i], hi[i], m)
        xj = _span(th[j], an["th_std_cond"][j], lo[j], hi[j], m)
        pts = []
        for a in xi:
            for b in xj:
                p = np.array(th, dtype=float)
                p[i], p[j] = a, b
                pts.append(p)
        model.batch(pts, "contour", f"contour {short[i]} x {short[j]}")
        Z = np.array([cost(p) for p in pts]).reshape(m, m).T
        X = [model.natural(np.where(np.arange(len(th)) == i, a, th))[i] for a in xi]
        Y = [model.natural(np.where(np.arange(len(th)) == j, b, th))[j] for b in xj]
        fig, ax = plt.subplots(figsize=(6, 4.8))
        cs = ax.contourf(X, Y, np.log10(Z - Z.min() + 1e-3 * max(Z.min(), 1e-9) + 1e-12), levels=14, cmap="viridis")
        dz = Z - cost(th)
        if dz.max() > 1.0:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                ax.contour(X, Y, dz, levels=[lv for lv in (1.0, 4.0) if lv < dz.max()],
                           colors="w", linewidths=1)
        fig.colorbar(cs, label="log10(chi2 - chi2 min)")
        b = model.natural(th)
        ax.plot([b[i]], [b[j]], "r*", ms=12)
        if spec.params[i]["scale"] == "log":
            ax.set_xscale("log")
        if spec.params[j]["scale"] == "log":
            ax.set_yscale("log")
        ax.set_xlabel(keys[i], fontsize=8)
        ax.set_ylabel(keys[j], fontsize=8)
        ax.set_title(f"objective: correlation {an_corr:+.2f} (white: 1 and 2 sigma)", fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "contour.png"), dpi=110)
        plt.close(fig)
