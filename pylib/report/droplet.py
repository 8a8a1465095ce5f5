"""Files and summary line of :class:`pylib.measure.droplet.DropletProfile`."""
from __future__ import annotations

from ..core.stats import nanmean
from ..io import write_csv, write_json
from . import plots


def write(a, outdir: str) -> dict:
    """droplet_timeseries.csv, droplet_profile.csv, droplet_summary.json and two PNGs."""
    res = a.results
    files = {"timeseries": write_csv(f"{outdir}/droplet_timeseries.csv", {k: res[k] for k in a.series})}
    tail = slice(-min(a.n_last, len(res.time)), None)
    prof_rho = nanmean(res.profile_rho[tail], axis=0)
    prof_P = nanmean(res.profile_P[tail], axis=0)
    files["profile"] = write_csv(f"{outdir}/droplet_profile.csv",
                                 {"r": res.profile_r, "rho": prof_rho, "P": prof_P})
    files["summary"] = write_json(f"{outdir}/droplet_summary.json", res.summary)
    fig, axes = plots.figure(3, size=(4.0, 3.2))
    t = res.time * plots.MS
    for ax, key, lab in zip(axes, ("roundness", "rho_bulk", "gamma"),
                            ("roundness", "bulk rho [kg/m3]", "gamma = dP R [N/m]")):
        ax.plot(t, res[key], ".-")
        ax.set_xlabel("t [ms]")
        ax.set_ylabel(lab)
    files["timeseries_png"] = plots.save(fig, f"{outdir}/droplet_timeseries.png")
    fig, (p_rho, p_P) = plots.figure(2, size=(4.5, 3.5))
    p_rho.plot(res.profile_r * plots.MM, prof_rho, "o-", ms=3)
    p_rho.set_ylabel("rho [kg/m3]")
    p_P.plot(res.profile_r * plots.MM, prof_P, "o-", ms=3)
    p_P.set_ylabel(f"{a.pressure_column} [Pa]")
    for ax in (p_rho, p_P):
        ax.axvline(a.f_bulk * res.R[-1] * plots.MM, color="0.5", ls="--", label="bulk edge")
        ax.axvline(res.R[-1] * plots.MM, color="k", ls=":", label="R")
        ax.set_xlabel("r [mm]")
    p_rho.legend()
    files["profile_png"] = plots.save(fig, f"{outdir}/droplet_profile.png")
    return files


def summary_line(a) -> str:
    s = a.results.summary
    g = s["gamma"] if s["gamma"] is not None else s["gamma_last"]
    tag = "" if s["gamma_converged"] else " (NOT converged)"
    return (f"droplet: gamma = {g:.4g} N/m{tag}, R = {s['R_last'] * 1e3:.4g} mm, "
            f"roundness {s['roundness_last']:.4f}, bulk rho {s['rho_bulk_last']:.1f} kg/m3")
