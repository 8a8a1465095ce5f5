"""The droplet in vacuum (thesis Sec. 4.1, 4.3): roundness, profiles, surface tension.

A 2.6 mm square of liquid relaxes to a circle under the inter-particle force. Per frame
:class:`DropletProfile` measures

- the radius ``R``: mean over angular bins of the distance of the outermost particle to
  the centre of mass ("R is measured from the outmost particle to the centre", Sec. 4.3);
- the bulk (``r < f_bulk R``) mean density and pressure;
- ``gamma = dP R``, the 2D Young-Laplace law (Eq. 4.3, gamma / R = dP) with dP the bulk
  pressure minus the vacuum's zero. The thesis uses the *total* pressure (EOS plus the
  inter-particle-force part); name that column with ``pressure_column`` when the deck
  dumps it (the default ``v_P`` is the EOS pressure only);
- the roundness: max / min over directions of the convex width (support-function width),
  1 for a circle, sqrt(2) for a square;
- radial profiles of density and pressure (Sec. 4.1).

:func:`kirkwood_buff_gamma` is the mechanical surface tension of a periodic slab.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial import ConvexHull, QhullError

from .. import io
from ..core import geometry
from ..core.stats import binned_mean, converged_mean
from .base import DumpAnalysis


def roundness(points, n_directions: int = 180) -> float:
    """max/min over ``n_directions`` of the width of the point set along a direction."""
    p = np.asarray(points, dtype=float)[:, :2]
    try:
        p = p[ConvexHull(p).vertices]
    except QhullError:
        return float("inf")
    phi = np.linspace(0.0, math.pi, n_directions, endpoint=False)
    proj = p @ np.vstack([np.cos(phi), np.sin(phi)])
    width = proj.max(axis=0) - proj.min(axis=0)
    return float(width.max() / width.min()) if width.min() > 0 else float("inf")


def kirkwood_buff_gamma(pxx, pyy, Ly):
    """Surface tension of a periodic liquid slab with two interfaces normal to y.

    Mechanical (Kirkwood-Buff) definition: gamma = integral over y of (P_N - P_T), one
    interface. With box-averaged pressure-tensor components (``pxx`` tangential, ``pyy``
    normal, in Pa with the 2D per-metre-of-depth convention, compression positive) over a
    box of height ``Ly`` holding two interfaces, gamma = 0.5 * Ly * (pyy - pxx) in N/m.
    Arrays are accepted (e.g. per frame)."""
    return 0.5 * np.asarray(Ly, dtype=float) * (np.asarray(pyy, dtype=float) - np.asarray(pxx, dtype=float))


class DropletProfile(DumpAnalysis):
    """Roundness, bulk density/pressure, gamma (Eq. 4.3) and radial profiles per frame.

    Parameters: ``pressure_column`` (dump column of the pressure used for dP, default
    ``v_P``), ``f_bulk`` (bulk = r < f_bulk R), ``nbins`` (radial profile bins),
    ``angular_bins`` (for R), ``n_last`` and ``rtol`` (convergence: relative spread of the
    last ``n_last`` frames). meta.json keys read: ``liquid_types``, ``L0``.

    ``results``: ``time``, ``step``, ``R``, ``roundness``, ``rho_bulk``, ``P_bulk``,
    ``n_bulk``, ``gamma`` (per frame); ``profile_r`` (bin centres, m) and
    ``profile_rho``, ``profile_P`` (frames x bins); ``summary`` (dict)."""
    scene = "droplet"
    help = "droplet in vacuum: roundness, profiles, gamma = dP R (Eq. 4.3)"
    series = ("time", "step", "R", "roundness", "rho_bulk", "P_bulk", "n_bulk", "gamma")

    @classmethod
    def add_arguments(cls, p):
        p.add_argument("--pressure-column", default="v_P",
                       help="dump column of the pressure for dP (default v_P, the EOS pressure)")
        p.add_argument("--f-bulk", type=float, default=0.5, help="bulk region r < F R (default 0.5)")
        p.add_argument("--n-last", type=int, default=5, help="frames judged for convergence")
        p.add_argument("--rtol", type=float, default=0.05, help="allowed relative spread")

    def __init__(self, dump, pressure_column: str = "v_P", f_bulk: float = 0.5, nbins: int = 40,
                 angular_bins: int = 36, n_last: int = 5, rtol: float = 0.05, meta=None, **kwargs):
        self.pressure_column = pressure_column
        columns = tuple(dict.fromkeys(("c_rho", pressure_column)))
        super().__init__(dump, meta=meta, columns=columns, **kwargs)
        self.f_bulk, self.nbins, self.angular_bins = f_bulk, nbins, angular_bins
        self.n_last, self.rtol = n_last, rtol

    def _prepare(self):
        self._rows = {k: [] for k in self.series}
        self._prof_rho, self._prof_P = [], []
        self._edges = None

    def _analyse(self, frame):
        liq = self.liquid(frame)
        xy = liq.x[:, :2]
        com = xy.mean(axis=0)
        r = np.hypot(*(xy - com).T)
        R = float(r[geometry.outermost_per_angle(xy, com, self.angular_bins)].mean())
        bulk = r < self.f_bulk * R
        if not bulk.any():
            raise io.EmptySelectionError(f"step {frame.step}: no particle within "
                                         f"{self.f_bulk} R = {self.f_bulk * R:.3g} m of the centre")
        P = liq.data[self.pressure_column]
        P_bulk = float(P[bulk].mean())
        row = self._rows
        row["time"].append(frame.time)
        row["step"].append(frame.step)
        row["R"].append(R)
        row["roundness"].append(roundness(xy))
        row["rho_bulk"].append(float(liq.rho[bulk].mean()))
        row["P_bulk"].append(P_bulk)
        row["n_bulk"].append(int(bulk.sum()))
        row["gamma"].append(P_bulk * R)                          # Eq. 4.3
        if self._edges is None:
            self._edges = np.linspace(0.0, 1.1 * r.max(), self.nbins + 1)
        self._prof_rho.append(binned_mean(r, liq.rho, self._edges))
        self._prof_P.append(binned_mean(r, P, self._edges))

    def _conclude(self):
        for k, v in self._rows.items():
            self.results[k] = np.asarray(v)
        self.results.profile_r = 0.5 * (self._edges[1:] + self._edges[:-1])
        self.results.profile_rho = np.array(self._prof_rho)
        self.results.profile_P = np.array(self._prof_P)
        summary = {"pressure_column": self.pressure_column, "f_bulk": self.f_bulk,
                   "n_frames": len(self.results.time)}
        for key in ("gamma", "roundness", "rho_bulk", "P_bulk", "R"):
            summary[f"{key}_last"] = float(self.results[key][-1])
            try:
                mean, err = self.converged(key)
                summary.update({key: mean, f"{key}_err": err, f"{key}_converged": True})
            except io.NotConvergedError as exc:
                summary.update({key: None, f"{key}_err": None, f"{key}_converged": False,
                                f"{key}_note": str(exc)})
        self.results.summary = summary

    def converged(self, key: str = "gamma", n_last: int | None = None, rtol: float | None = None):
        """(mean, standard error) of ``results[key]`` over the last ``n_last`` frames;
        :class:`pylib.io.NotConvergedError` if their relative spread exceeds ``rtol``."""
        return converged_mean(self.results[key], n_last or self.n_last,
                              self.rtol if rtol is None else rtol, name=f"droplet {key}")

    def not_converged(self):
        s = self.results.summary
        return None if s["gamma_converged"] else s["gamma_note"]
