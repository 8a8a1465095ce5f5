"""The plots of the tube's angle table (pylib.studies.tube_table; thesis Figs. 5.3-5.7): the
dynamic angle against Ca, the Eq. 2.9 and Cox-Voinov fits, the pooled frame histograms and
every run's angle against time.  The table builds the numbers; this module draws them."""
from __future__ import annotations

import math
import os

import numpy as np

from . import plots
from .tube import plot_dynamic_angle_histogram


def plot_pooled_histograms(out: str, pooled: dict, theta_s: float) -> dict:
    """Thesis Figs. 5.4, 5.7: the smoothed density histogram of every frame's (Ca, |cos th_d -
    cos th_s|), pooled per (direction, eta*) group ({key: (Ca, theta, n_runs)}), with the
    Eq. 2.9 fit to the frames; tube_histogram_<direction>_eta<eta*>.png."""
    files = {}
    for (direction, etastar), (ca, th, n_runs) in sorted(pooled.items()):
        name = f"histogram_{direction}_eta{etastar:g}"
        try:
            files[name] = plot_dynamic_angle_histogram(
                os.path.join(out, f"tube_{name}.png"), ca, th, theta_s,
                title=f"{direction}, eta* = {etastar:g} Pa s, {n_runs} runs")
        except (ValueError, np.linalg.LinAlgError):
            pass                      # too few usable frames for a fit
    return files


def plot_fits(path: str, rows, fits) -> str:
    """|cos th_d - cos th_s| against Ca per group, with the Eq. 2.9 fit (thesis Figs. 5.4, 5.7)."""
    fig, ax = plots.figure(size=(5.5, 4.2))
    colours = {}
    for k, f in enumerate(fits):
        colours[(f["direction"], f["etastar"])] = f"C{k}"
    for r in rows:
        c = colours.get((r["direction"], r["etastar"]), "0.6")
        ax.plot(r["Ca"], max(r["cos_diff"], 1e-4), "o" if r["direction"] == "advancing" else "s", color=c)
    for f in fits:
        p = f["eq2.9"]
        if "A" not in p:
            continue
        ca = np.logspace(np.log10(min(r["Ca"] for r in rows)), np.log10(max(r["Ca"] for r in rows)), 50)
        ax.plot(ca, p["A"] * ca ** p["B"], "-", color=colours[(f["direction"], f["etastar"])],
                label=f"{f['direction']}, eta* = {f['etastar']:g}: B = {p['B']:.2f} +- {p['sigma_B']:.2f}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Ca = eta v_t / gamma")
    ax.set_ylabel("|cos theta_d - cos theta_s|")
    if fits:
        ax.legend(fontsize=7)
    return plots.save(fig, path)


def plot_cox_voinov(path: str, rows, fits, theta_s: float) -> str:
    """theta_d^3 - theta_s^3 against the signed Ca (advancing > 0), each run with its error
    (open symbols: transient), and the Cox-Voinov lines k Ca of the 'both' fits."""
    fig, ax = plots.figure(size=(5.5, 4.2))
    ts3 = math.radians(theta_s) ** 3
    etas = sorted({r["etastar"] for r in rows})
    for r in rows:
        c = f"C{etas.index(r['etastar'])}"
        sgn = 1.0 if r["direction"] == "advancing" else -1.0
        th = math.radians(r["theta_d"])
        err = 3.0 * th ** 2 * math.radians(math.hypot(r["theta_d_err"], r.get("theta_d_sys") or 0.0))
        ax.errorbar(sgn * r["Ca"], th ** 3 - ts3, yerr=err, fmt="o", color=c,
                    mfc="none" if r.get("steady") == "transient" else c,
                    label=f"eta* = {r['etastar']:g} Pa s")
    for f in fits:
        if f["direction"] != "both" or "k" not in f:
            continue
        c = f"C{etas.index(f['etastar'])}"
        ca = np.linspace(-max(r["Ca"] for r in rows), max(r["Ca"] for r in rows), 3)
        ax.plot(ca, f["k"] * ca, "-", color=c,
                label=f"9 ln(L/Ls) = {f['k']:.1f} +- {f['k_err']:.1f} (eta* = {f['etastar']:g})")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.axvline(0.0, color="k", lw=0.5)
    ax.set_xlabel("Ca (advancing > 0, receding < 0)")
    ax.set_ylabel("theta_d^3 - theta_s^3 [rad^3]")
    plots.unique_legend(ax)
    return plots.save(fig, path)


def plot_angles_vs_ca(path: str, rows, static) -> str:
    fig, ax = plots.figure(size=(5.5, 4.2))
    styles = {("advancing", True): ("o", "C0"), ("receding", True): ("s", "C3"),
              ("advancing", False): ("o", "0.5"), ("receding", False): ("s", "0.3")}
    for r in rows:
        ivf = bool(r["etastar"])
        m, c = styles[(r["direction"], ivf)]
        ax.errorbar(r["Ca"], r["theta_d"], yerr=r["theta_d_std"], fmt=m, color=c, mfc=c if ivf else "none",
                    label=f"{r['direction']}, eta* = {r['etastar']:g} Pa s")
    ax.axhline(static["theta_s"], color="k", ls="--", lw=0.8, label=f"static {static['theta_s']:.1f} deg")
    ax.set_xscale("log")
    ax.set_xlabel("Ca = eta v_t / gamma")
    ax.set_ylabel("dynamic contact angle [deg]")
    plots.unique_legend(ax)
    return plots.save(fig, path)


def plot_angles_vs_time(path: str, series) -> str:
    """Every run's angle against time (``series``: (run name, time [s], angle [deg])); repeats of
    one case (``..._s<seed>``) share its colour and one legend entry."""
    curves, colours = [], {}
    names = [name for name, _, _ in series]
    for name, time, theta in series:
        case = name.rsplit("_s", 1)[0] if "_s" in name.rsplit("_eta", 1)[-1] else name
        first = case not in colours
        colours.setdefault(case, f"C{len(colours) % 10}")
        label = (case + (" (repeats)" if any(n.startswith(case + "_s") for n in names) else "")
                 if first else None)
        curves.append((np.asarray(time, float) * plots.MS, theta, ".-",
                       {"ms": 2, "label": label, "color": colours[case]}))
    return plots.lines(path, curves, "t [ms]", "contact angle (both walls) [deg]", size=(6.0, 4.0),
                       legend_size=7)
