"""Files and summary line of :class:`pylib.measure.oscillation.DropOscillation`."""
from __future__ import annotations

import numpy as np

from ..core.damped import damped_cosine
from ..io import write_csv, write_json
from . import plots


def write(a, outdir: str) -> dict:
    """oscillation_timeseries.csv, oscillation_summary.json, oscillation.png (a(t) with the
    fit and the theory's curve of the same start, the area-moment amplitude, mode 4)."""
    res, s = a.results, a.results.summary
    files = {"timeseries": write_csv(f"{outdir}/oscillation_timeseries.csv", a.table()),
             "summary": write_json(f"{outdir}/oscillation_summary.json", s)}
    R = s["R"]
    t = res.time * plots.MS
    fig, (ax, bx) = plots.figure(2, size=(5.5, 4.0))
    ax.plot(t, res.a / R, ".", ms=3, color="tab:blue", label="surface mode (equal-area r(phi))")
    ax.plot(t, res.a_moment / R, "-", lw=0.6, color="tab:green", label="area moment")
    if res.fit is not None:
        f = res.fit
        ax.plot(t, res.a_fit / R, "k-", lw=1.0,
                label=f"fit: omega = {f.omega:.0f} +- {f.sigma_omega:.0f}/s, beta = {f.beta:.0f} +- {f.sigma_beta:.0f}/s")
        if s.get("omega_theory"):
            th = damped_cosine(res.time, f.a0, s["beta_theory"], s["omega_theory"], f.phase, f.offset)
            ax.plot(t, th / R, "r--", lw=1.0,
                    label=f"theory: omega = {s['omega_theory']:.0f}/s, beta = {s['beta_theory']:.0f}/s")
        ax.axvspan(s["t_start"] * plots.MS, s["t_stop"] * plots.MS, color="0.9", zorder=0)
    ax.axhline(0, color="0.5", lw=0.5)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel(f"a_{s['mode']} / R")
    ax.legend(fontsize=7)
    title = f"R = {R * 1e3:.3f} mm = {s['R_over_L0']:.0f} L0"
    if s.get("gamma_implied"):
        title += f"; gamma implied {s['gamma_implied']:.4f} +- {s['sigma_gamma_implied']:.4f} N/m"
    ax.set_title(title, fontsize=8)
    if res.fit is not None:
        bx.plot(t, (res.a - res.a_fit) / R, ".", ms=3, label="surface - fit")
    bx.plot(t, res.a_perp / R, "-", lw=0.8, label="perpendicular component")
    bx.plot(t, res.amp_4 / R, "-", lw=0.8, label="|mode 4|")
    plots.labels(bx, "t [ms]", "/ R", legend=7)
    files["png"] = plots.save(fig, f"{outdir}/oscillation.png")
    return files


def summary_line(a) -> str:
    s = a.results.summary
    if not s.get("fit_ok"):
        return f"oscillation: no oscillation fitted ({s.get('note')}); max |a|/R = {s.get('a_max_over_R', np.nan):.3g}"
    line = (f"oscillation: omega = {s['omega']:.1f} +- {s['sigma_omega']:.1f} rad/s, beta = "
            f"{s['beta']:.1f} +- {s['sigma_beta']:.1f} 1/s (a0/R = {s['a0_over_R']:.3f}, {s['periods']:.1f} periods)")
    if s.get("omega_theory"):
        line += (f"; theory {s['omega_theory']:.1f} rad/s ({100 * s['omega_rel_err']:+.1f}%), "
                 f"{s['beta_theory']:.1f} 1/s ({100 * s['beta_rel_err']:+.1f}%; weak damping "
                 f"{s['beta_weak']:.1f}); gamma implied {s['gamma_implied']:.4f} +- {s['sigma_gamma_implied']:.4f} N/m")
    return line
