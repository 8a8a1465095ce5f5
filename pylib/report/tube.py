"""Files, plots and summary line of :class:`pylib.measure.tube.TubeMeniscus`: the meniscus
table, angles and v_t against time, the velocity field (thesis Fig. 5.12) and the
dynamic-angle density histogram with its power-law fit (Figs. 5.4, 5.7)."""
from __future__ import annotations

import numpy as np

from ..core import fit as fitting
from ..io import write_csv, write_json
from ..measure.tube import dynamic_angle_histogram
from . import plots


def plot_velocity(a, index: int, path: str, every: int = 1) -> str:
    """Velocity field of frame ``index`` (thesis Fig. 5.12): liquid arrows, solids grey."""
    fr = a.frame_at(index)
    liq = fr.of_types(a.liquid_types)
    sol = fr.of_types(a.solid_types) if a.solid_types else None
    return plots.velocity_field(path, liq.x, liq.v, None if sol is None else sol.x, every,
                                title=f"t = {fr.time * 1e3:.4g} ms")


def plot_dynamic_angle_histogram(path: str, ca, theta_d, theta_s: float, form: str = "eq2.9",
                                 title: str = "", bins=(60, 60), sigma: float = 1.5) -> str:
    """Write the Fig. 5.4-style plot: smoothed density histogram with the fitted A Ca^B line."""
    H, xe, ye, fit = dynamic_angle_histogram(ca, theta_d, theta_s, form, bins, sigma)
    ca = np.abs(np.asarray(ca, dtype=float))
    ok = np.isfinite(ca) & (ca > 0)
    lx = np.linspace(xe[0], xe[-1], 200)
    label = f"A = {fit.A:.3g}, B = {fit.B:.3g}"
    ylabel = "|cos th_d - cos th_s|" + (" / (1 + cos th_s)" if form == "seebergh_berg" else "")
    return plots.density_histogram(path, np.log10(ca[ok]), fitting.cos_difference(
        np.asarray(theta_d, dtype=float)[ok], theta_s, form), "log10 Ca", ylabel,
        curve=(lx, fit(10 ** lx), label), title=title, bins=bins, sigma=sigma)


def write(a, outdir: str) -> dict:
    """tube_meniscus.csv, tube_summary.json, tube_angles.png, tube_velocity.png and,
    with theta_s and Ca known, tube_histogram.png (Fig. 5.4 style)."""
    r = a.results
    files = {"meniscus": write_csv(f"{outdir}/tube_meniscus.csv", a.table()),
             "summary": write_json(f"{outdir}/tube_summary.json", r.summary)}
    fig, (angles, speed) = plots.figure(2, size=(4.5, 3.5))
    for k in ("theta_left", "theta_right"):
        angles.plot(r.time * plots.MS, r[k], ".-", ms=3, label=k.split("_")[1])
    angles.set_xlabel("t [ms]")
    angles.set_ylabel("contact angle [deg]")
    angles.legend()
    speed.plot(r.time * plots.MS, r.v_t, ".-", ms=3)
    speed.set_xlabel("t [ms]")
    speed.set_ylabel("v_t [m/s]")
    files["angles_png"] = plots.save(fig, f"{outdir}/tube_angles.png")
    files["velocity_png"] = plot_velocity(a, a.frames[-1] if len(a.frames) else -1,
                                          f"{outdir}/tube_velocity.png")
    if a.theta_s is not None and np.isfinite(r.Ca).sum() >= 3:
        files["histogram_png"] = plot_dynamic_angle_histogram(
            f"{outdir}/tube_histogram.png", r.Ca, r.theta_mean, a.theta_s,
            title=f"{r.summary['direction']}")
    return files


def summary_line(a) -> str:
    s = a.results.summary
    line = (f"tube ({s['direction']}): theta = {s['theta_mean']:.2f} +- {s['theta_mean_err']:.2g} deg "
            f"(left {s['theta_left']:.2f}, right {s['theta_right']:.2f}), v_t = {s['v_t']:.3g} m/s, "
            f"Ca = {s['Ca']:.3g}, {s['n_frames']} frames")
    if s.get("n_detached"):
        line += f"; DETACHED: {s['note_detached']}"
    qs = a.theta_s_source
    if qs:
        line = (f"quasi-static angle from {qs['run_dir']}: {qs['theta_mean']:.2f} deg "
                f"({qs['n_frames']} frames)\n" + line)
    return line
