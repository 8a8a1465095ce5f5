"""Surface tension of a periodic liquid slab from the pressure-tensor anisotropy.

``inputs/slab.in`` writes ``gamma.txt`` (fix ave/time: step, gamma, bulk density) where
gamma = (W_yy - W_xx) / (2 Lx) is the mechanical (Kirkwood-Buff) surface tension of the
two flat interfaces (W = pair virial; :func:`pylib.droplet.kirkwood_buff_gamma` is the
same in pressures).  :class:`SlabTension` averages the second half of the series and
gives the standard error from block averages (the slab breathes: samples are correlated).
"""
from __future__ import annotations

import os

import numpy as np

from . import io, plots
from .analysis import write_json


def block_error(x, nblocks: int = 5) -> float:
    """Standard error of the mean of a correlated series from ``nblocks`` block means."""
    x = np.asarray(x, float)
    n = len(x) // nblocks
    if n < 1:
        return float("nan")
    means = x[: n * nblocks].reshape(nblocks, n).mean(axis=1)
    return float(means.std(ddof=1) / np.sqrt(nblocks))


class SlabTension:
    """gamma and bulk density of a slab run folder (``RUN_DIR/gamma.txt``)."""

    def __init__(self, run_dir: str, t_start_fraction: float = 0.5):
        self.run_dir = run_dir
        self.meta = io.read_meta(run_dir)
        self.path = os.path.join(run_dir, "gamma.txt")
        if not os.path.exists(self.path):
            raise FileNotFoundError(f"{self.path}: no gamma.txt; run inputs/slab.in with -var out {run_dir}")
        self.fraction = t_start_fraction
        self.results = {}

    def run(self, *args, **kwargs):
        data = np.loadtxt(self.path, comments="#", ndmin=2)
        if len(data) < 4:
            raise io.NotConvergedError(f"{self.path}: {len(data)} samples; run longer")
        step, gamma, rho = data[:, 0], data[:, 1], data[:, 2]
        keep = step >= step[0] + self.fraction * (step[-1] - step[0])
        from MDAnalysis.analysis.results import Results
        self.results = Results(step=step, gamma_series=gamma, rho_series=rho,
                               summary={"gamma": float(gamma[keep].mean()),
                                    "gamma_err": block_error(gamma[keep]),
                                    "rho_bulk": float(rho[keep].mean()),
                                    "rho_bulk_err": block_error(rho[keep]),
                                    "alpha1": self.meta.get("alpha1"), "L0": self.meta.get("L0"),
                                    "n_samples": int(keep.sum())})
        return self

    def save(self, outdir=None):
        outdir = outdir or os.path.join(self.run_dir, "analysis")
        os.makedirs(outdir, exist_ok=True)
        files = {"summary": os.path.join(outdir, "slab_summary.json"),
                 "plot": os.path.join(outdir, "slab_gamma.png")}
        write_json(files["summary"], self.results["summary"])
        fig, ax = plots.figure()
        t = self.results["step"] * float(self.meta.get("dt", 1.0))
        ax.plot(t * 1e3, self.results["gamma_series"], label="gamma (Kirkwood-Buff)")
        ax.axhline(self.results["summary"]["gamma"], ls="--", c="k", lw=0.8)
        ax.set_xlabel("t [ms]")
        ax.set_ylabel("gamma [N/m]")
        ax.legend()
        plots.save(fig, files["plot"])
        return files

    def summary_line(self) -> str:
        s = self.results["summary"]
        return (f"slab: gamma = {s['gamma']:.4f} +- {s['gamma_err']:.4f} N/m, bulk density = "
                f"{s['rho_bulk']:.2f} kg/m3 ({s['n_samples']} samples)")
