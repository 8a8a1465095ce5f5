"""Files and summary line of :class:`pylib.measure.rise.CapillaryRise`."""
from __future__ import annotations

import numpy as np

from ..io import write_csv, write_json
from . import plots


def write(a, outdir: str) -> dict:
    """rise_timeseries.csv, rise_profile.csv, rise_summary.json and rise.png (h(t) with
    Jurin and Lucas-Washburn, the Washburn plot, the contact angle, the velocity profile)."""
    r, s = a.results, a.results.summary
    files = {"timeseries": write_csv(f"{outdir}/rise_timeseries.csv", a.table()),
             "profile": write_csv(f"{outdir}/rise_profile.csv",
                                  {"x": r.profile_x, "u_over_U": r.profile_u, "sem": r.profile_sem,
                                   "parabola": r.profile_fit}),
             "summary": write_json(f"{outdir}/rise_summary.json", s)}
    t = r.time * plots.MS
    fig, axes = plots.figure(2, 2, size=(5.2, 3.8))
    ax, bx, cx, dx = axes
    ax.plot(t, r.h * plots.MM, ".", ms=3, label="h = y_in - z0 (measured)")
    ax.plot(t, (r.h_cl - (r.y_out - s["S"] / s["W_e"])) * plots.MM, "-", lw=0.6, color="0.5",
            label="contact line")
    for tag, style in (("noslip", "k--"), ("slip", "r-")):
        curve = r[f"h_washburn_{tag}"]
        if np.isfinite(curve).any():
            ax.plot(t, curve * plots.MM, style, lw=1.0, label=f"Lucas-Washburn, {tag.replace('noslip', 'no slip')}")
    ax.axhline(s["h_eq"] * plots.MM, color="tab:blue", lw=0.8, ls=":", label="h_eq measured (S/w)")
    if s.get("h_jurin"):
        ax.axhline(s["h_jurin"] * plots.MM, color="tab:red", lw=0.8, ls=":",
                   label=f"Jurin at {s['theta_static']:.1f} deg")
    ax.axvspan(s["t_eq"] * plots.MS, s["t_end"] * plots.MS, color="0.92", zorder=0)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("h [mm]")
    ax.legend(fontsize=6)
    if "washburn_slope" in s:
        ok = np.isfinite(r.h) & np.isfinite(r.dLdt)
        bx.plot(r.h[ok] * plots.MM, (r.L * r.dLdt)[ok] * 1e6, ".", ms=2, color="0.6", label="all frames")
        hh = np.linspace(0, max(s["washburn_h_eq"], s["h_eq"]), 50)
        bx.plot(hh * plots.MM, (s["washburn_intercept"] + s["washburn_slope"] * hh) * 1e6, "k-",
                label=f"fit: h_eq = {s['washburn_h_eq'] * 1e3:.2f} mm, m/(w2/12) = {s.get('mobility_ratio_noslip', np.nan):.2f}")
        bx.set_ylim(min(0, bx.get_ylim()[0]), None)
        bx.axhline(0, color="0.5", lw=0.5)
        bx.legend(fontsize=6)
    bx.set_xlabel("h [mm]")
    bx.set_ylabel("L dL/dt [mm2/s]")
    cx.plot(t, r.theta_left, ".", ms=2, label="left")
    cx.plot(t, r.theta_right, ".", ms=2, label="right")
    cx.axhline(s["theta_static"], color="k", lw=0.8, ls="--",
               label=f"static {s['theta_static']:.1f} deg (averaged meniscus)")
    cx.set_xlabel("t [ms]")
    cx.set_ylabel("contact angle [deg]")
    cx.legend(fontsize=6)
    dx.errorbar((r.profile_x - 0.5 * (a.x_l + a.x_r)) * plots.MM, r.profile_u, r.profile_sem, fmt="o", ms=3,
                label="v_y / U (rising frames)")
    dx.plot((r.profile_x - 0.5 * (a.x_l + a.x_r)) * plots.MM, r.profile_fit, "k-",
            label=f"parabola, slip b = {s.get('slip_b', np.nan) * 1e6:.0f} um")
    for xw in (a.x_l, a.x_r):
        dx.axvline((xw - 0.5 * (a.x_l + a.x_r)) * plots.MM, color="0.3", lw=0.8)
    plots.labels(dx, "x [mm]", "v_y / U", legend=6)
    files["png"] = plots.save(fig, f"{outdir}/rise.png")
    return files


def summary_line(a) -> str:
    s = a.results.summary
    line = (f"rise: h_eq = {s['h_eq'] * 1e3:.3f} +- {s['h_eq_err'] * 1e3:.3f} mm ({s['h_eq_steady']}), "
            f"static angle {s['theta_static']:.1f} +- {s['theta_static_err']:.1f} deg")
    if s.get("h_jurin"):
        line += f"; Jurin {s['h_jurin'] * 1e3:.3f} +- {s['h_jurin_err'] * 1e3:.3f} mm ({100 * s['h_eq_rel_err']:+.1f}%)"
    if "slip_b" in s:
        line += f"; slip b = {s['slip_b'] * 1e6:.1f} +- {s['slip_b_err'] * 1e6:.1f} um"
    if "mobility_ratio_noslip" in s:
        line += (f"; Washburn mobility / (w2/12) = {s['mobility_ratio_noslip']:.3f} +- "
                 f"{s['mobility_measured_err'] / s['mobility_noslip']:.3f}")
    return line
