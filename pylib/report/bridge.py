"""Files, plots and summary line of :class:`pylib.measure.bridge.BridgeRupture`: the frame
table, the time series, the measured and modelled capillary forces, and the density,
pressure and velocity fields of the last frame (thesis Figs. 6.3, 6.5, 6.8)."""
from __future__ import annotations

from ..io import write_csv, write_json
from . import plots


def plot_fields(a, index: int, outdir: str) -> dict:
    """Density/pressure scatter (Figs. 6.3, 6.5) and velocity field (Fig. 6.8) of frame ``index``."""
    fr = a.frame_at(index)
    liq = fr.of_types(a.liquid_types)
    sol = fr.of_types(a.top_types + a.bottom_types).x
    title = f"t = {fr.time * 1e3:.4g} ms"
    return {"fields_png": plots.frame_fields(f"{outdir}/bridge_fields.png", liq.x, liq.rho,
                                             liq.pressure, sol, title),
            "velocity_png": plots.velocity_field(f"{outdir}/bridge_velocity.png", liq.x, liq.v,
                                                 sol, title=title)}


def write(a, outdir: str) -> dict:
    """bridge_frames.csv, bridge_summary.json, bridge_timeseries.png, bridge_forces.png,
    and the fields and velocity of the last frame."""
    r = a.results
    files = {"frames": write_csv(f"{outdir}/bridge_frames.csv", {k: r[k] for k in a.series}),
             "summary": write_json(f"{outdir}/bridge_summary.json", r.summary)}
    fig, (sizes, parts) = plots.figure(2, size=(4.5, 3.5))
    t = r.time * plots.MS
    sizes.plot(t, r.neck_radius * plots.MM, ".-", label="neck radius")
    sizes.plot(t, r.gap * plots.MM, ".-", label="gap")
    if r.summary["rupture_time"] is not None:
        sizes.axvline(r.summary["rupture_time"] * plots.MS, color="r", ls="--", label="rupture")
    sizes.set_xlabel("t [ms]")
    sizes.set_ylabel("[mm]")
    sizes.legend(fontsize=8)
    n = r.n_bridge + r.n_top + r.n_bottom + r.n_free
    for key in ("n_bridge", "n_top", "n_bottom", "n_free"):
        parts.plot(t, r[key] / n, ".-", label=key[2:])
    parts.set_xlabel("t [ms]")
    parts.set_ylabel("fraction of the liquid")
    parts.legend(fontsize=8)
    files["timeseries_png"] = plots.save(fig, f"{outdir}/bridge_timeseries.png")
    fig, ax = plots.figure()
    if r.forces is not None:
        ax.plot(r.forces["time"] * plots.MS, -r.forces["Fy_top"], "-", label="measured, top (-Fy)")
        ax.plot(r.forces["time"] * plots.MS, r.forces["Fy_bottom"], "-", label="measured, bottom (Fy)")
    ax.plot(t, r.F_model_top, "o", ms=3, label="2D Laplace + contact lines, top")
    ax.plot(t, r.F_model_bottom, "s", ms=3, label="2D Laplace + contact lines, bottom")
    ax.plot(t, r.F_eq210_top, "x", ms=4, label="2D Eq. 2.10 analogue (a, theta, H), top")
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("capillary force [N/m]")
    ax.legend(fontsize=7)
    files["forces_png"] = plots.save(fig, f"{outdir}/bridge_forces.png")
    files.update(plot_fields(a, a.frames[-1] if len(a.frames) else -1, outdir))
    return files


def summary_line(a) -> str:
    s = a.results.summary
    om = (f"omega = {s['omega']:.3f} (bottom {s['omega_bottom']:.3f}, satellites "
          f"{s['omega_satellite']:.3f}; {s['omega_at_rupture']:.3f} at rupture)"
          if s["omega"] is not None else "omega undefined")
    rt = f"{s['rupture_time'] * 1e3:.4g} ms" if s["rupture_time"] is not None else "never"
    return f"bridge: {s['mode']}, rupture at {rt}, {om}, final gap {s['final_gap'] * 1e3:.3g} mm"
