"""Files and summary line of :class:`pylib.measure.slab.SlabTension`."""
from __future__ import annotations

import os

from ..io import write_json
from . import plots


def write(a, outdir: str) -> dict:
    """slab_summary.json and slab_gamma.png (the series and its mean)."""
    files = {"summary": os.path.join(outdir, "slab_summary.json"),
             "plot": os.path.join(outdir, "slab_gamma.png")}
    write_json(files["summary"], a.results["summary"])
    fig, ax = plots.figure()
    t = a.results["step"] * float(a.meta.get("dt", 1.0))
    ax.plot(t * 1e3, a.results["gamma_series"], label="gamma (Kirkwood-Buff)")
    ax.axhline(a.results["summary"]["gamma"], ls="--", c="k", lw=0.8)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel("gamma [N/m]")
    ax.legend()
    plots.save(fig, files["plot"])
    return files


def summary_line(a) -> str:
    s = a.results["summary"]
    return (f"slab: gamma = {s['gamma']:.4f} +- {s['gamma_err']:.4f} N/m, bulk density = "
            f"{s['rho_bulk']:.2f} kg/m3 ({s['n_samples']} samples)")
