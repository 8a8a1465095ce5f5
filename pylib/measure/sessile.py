"""Static contact angle of a sessile drop on a horizontal plate (thesis Sec. 4.4, Fig. 4.8-4.9).

Per frame :class:`SessileContactAngle`

1. takes the liquid (its largest connected piece, so a splashed particle cannot bias it);
2. leaves out the ``skip_layers`` liquid layers next to the plate (y < plate_top +
   skip_layers L0), as the thesis does for the tube (Sec. 5.1, "the first three layers ...
   are neglected"; Sec. 2.2.3), takes the outermost of the remaining liquid particles per
   angular bin around the drop's centroid, and keeps those that are free-surface
   particles (neighbour-count deficiency, plate particles counted as neighbours) -- so a
   depleted band inside the drop (the model adsorbs a dense first layer on a wetting
   plate) is never mistaken for its surface;
3. fits a circle to them; the free surface lies half a spacing beyond the outermost
   particle centres, so the fitted radius is increased by ``radius_offset`` (default
   L0 / 2, the same convention as the plate surface = top solid row + L0 / 2);
4. takes the angle where the circle meets the plate, inside the liquid:
   cos(theta) = (plate_top - yc) / R. The whole-drop circle gives ``theta``; circles fitted
   separately to the left and the right half of the surface give ``theta_left`` and
   ``theta_right`` (their mean and difference show asymmetry).

Angles are in degrees and recovered from ~20 to ~160 degrees.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np

from .. import io
from ..core import geometry
from ..core.stats import converged_mean
from .base import DumpAnalysis


def cap_angle_uncertainty(fit: geometry.CircleFit, y_plate: float) -> float:
    """1-sigma error (deg) of cos(theta) = (yp - yc)/R from the fit covariance of (yc, R)."""
    u = (y_plate - fit.yc) / fit.R
    s = math.sqrt(max(1.0 - u * u, 1e-12))
    grad = np.array([0.0, 1.0 / (fit.R * s), u / (fit.R * s)])     # d theta / d(xc, yc, R)
    return math.degrees(math.sqrt(max(grad @ fit.cov @ grad, 0.0)))


def drop_surface(liquid_xy, L0: float, plate_top: float, skip_layers: float = 3,
                 solid_xy=None, angular_bins: int = 120) -> np.ndarray:
    """Indices of the free-surface particles of a drop used for its circle fit."""
    xy = np.asarray(liquid_xy)[:, :2]
    surf = geometry.free_surface_mask(xy, L0, others=solid_xy)
    above = np.flatnonzero(xy[:, 1] > plate_top + skip_layers * L0)
    if len(above) < 6:
        raise io.EmptySelectionError(f"{len(above)} liquid particles above {skip_layers} layers "
                                     "from the plate; a circle fit needs 6")
    centre = xy[above].mean(axis=0)
    outer = above[geometry.outermost_per_angle(xy[above], centre, angular_bins)]
    cand = outer[surf[outer]]
    if len(cand) < 6:
        raise io.EmptySelectionError(f"{len(cand)} free-surface particles above "
                                     f"{skip_layers} layers from the plate; a circle fit needs 6")
    return cand


def trim_inner(points, tol: float, rounds: int = 3) -> np.ndarray:
    """Points of a circular surface without those lying more than ``tol`` inside the
    fitted circle (particles of a depleted band inside the drop that the surface
    detection caught), refitting after each round."""
    p = np.asarray(points)[:, :2]
    for _ in range(rounds):
        if len(p) < 8:
            break
        fit = geometry.fit_circle(p)
        d = np.hypot(p[:, 0] - fit.xc, p[:, 1] - fit.yc)
        keep = d > fit.R - tol
        if keep.all():
            break
        p = p[keep]
    return p


def sessile_angles(points, plate_top: float, radius_offset: float, trim: float = None) -> dict:
    """Circle fits of drop-surface ``points`` and their angles with the plate y = plate_top.
    ``trim`` (a length, e.g. 2 L0): leave out points that far inside the fitted circle."""
    p = np.asarray(points)[:, :2]
    if trim:
        p = trim_inner(p, trim)
    fit = geometry.fit_circle(p)
    fit = dataclasses.replace(fit, R=fit.R + radius_offset)
    out = {"theta": geometry.plate_angle(fit.yc, fit.R, plate_top),
           "sigma_theta": cap_angle_uncertainty(fit, plate_top), "R": fit.R, "xc": fit.xc,
           "yc": fit.yc, "rms": fit.rms, "n_surface": len(p), "fit": fit}
    for side, half, wetted in (("left", p[:, 0] < fit.xc, +1), ("right", p[:, 0] >= fit.xc, -1)):
        pts = p[half]
        if len(pts) < 4:
            out[f"theta_{side}"] = float("nan")
            continue
        hf = geometry.fit_circle(pts)
        hf = dataclasses.replace(hf, R=hf.R + radius_offset)
        near = pts[np.argmin(pts[:, 1])]
        out[f"theta_{side}"] = geometry.circle_wall_angle(hf, geometry.Wall("y", plate_top, +1, wetted), near)
    out["theta_mean"] = 0.5 * (out["theta_left"] + out["theta_right"])
    out["theta_diff"] = out["theta_left"] - out["theta_right"]
    h = fit.R ** 2 - (plate_top - fit.yc) ** 2
    half_base = math.sqrt(h) if h > 0 else float("nan")
    out["x_left"], out["x_right"] = fit.xc - half_base, fit.xc + half_base
    return out


class SessileContactAngle(DumpAnalysis):
    """Static contact angle of a sessile drop, per frame and time-averaged.

    meta.json keys read: ``L0``, ``liquid_types``, ``solid_types``, ``plate_top``,
    ``skip_layers`` (default 3).

    ``results`` per frame: ``time``, ``step``, ``theta`` (whole-drop circle),
    ``sigma_theta`` (from the fit covariance), ``theta_left``, ``theta_right``,
    ``theta_mean``, ``theta_diff``, ``R``, ``xc``, ``yc``, ``x_left``, ``x_right``
    (contact points), ``rms``, ``n_surface``; ``summary``: time averages over the frames
    at t >= ``t_start`` (``theta``, ``theta_err`` = standard error, ``theta_std``, the
    same for left/right/mean/diff) and ``converged`` (spread of the last ``n_last``
    frames within ``atol_deg``)."""
    scene = "sessile"
    help = "sessile drop: static contact angle (circle fit)"
    columns = ()
    series = ("time", "step", "theta", "sigma_theta", "theta_left", "theta_right", "theta_mean",
             "theta_diff", "R", "xc", "yc", "x_left", "x_right", "rms", "n_surface")

    def __init__(self, dump, t_start: float = 0.0, radius_offset=None, angular_bins: int = 120,
                 link: float = 1.5, n_last: int = 5, atol_deg: float = 2.0, meta=None, **kwargs):
        super().__init__(dump, meta=meta, **kwargs)
        self.plate_top = self.meta_value("plate_top", kind=float)
        self.skip_layers = self.meta_value("skip_layers", 3, kind=float)
        self.radius_offset = 0.5 * self.L0 if radius_offset is None else float(radius_offset)
        self.t_start, self.angular_bins, self.link = t_start, angular_bins, link
        self.n_last, self.atol_deg = n_last, atol_deg

    @classmethod
    def add_arguments(cls, p):
        p.add_argument("--t-start", type=float, default=0.0, help="leave out frames before this time (s)")
        p.add_argument("--angular-bins", type=int, default=120, help="bins of the outermost-particle pick")

    def _prepare(self):
        self._rows = {k: [] for k in self.series}
        self.last_fit = None

    def _analyse(self, frame):
        liq = self.liquid(frame)
        drop = liq.select(geometry.largest_cluster(liq.x, self.link * self.L0))
        solid = frame.of_types(self.solid_types).x[:, :2] if self.solid_types else None
        idx = drop_surface(drop.x, self.L0, self.plate_top, self.skip_layers, solid, self.angular_bins)
        a = sessile_angles(drop.x[idx], self.plate_top, self.radius_offset, trim=2.0 * self.L0)
        a.update(time=frame.time, step=frame.step)
        for k in self.series:
            self._rows[k].append(a[k])
        self.last_fit = (drop.x[:, :2], drop.x[idx, :2], a["fit"], solid)   # drawn by the report

    def _conclude(self):
        for k, v in self._rows.items():
            self.results[k] = np.asarray(v, dtype=float)
        sel = self.results.time >= self.t_start
        if not sel.any():
            raise io.EmptySelectionError(f"{self.dump_path}: no frame at t >= t_start = {self.t_start} s")
        s = {"n_frames": int(sel.sum()), "t_start": self.t_start, "plate_top": self.plate_top,
             "skip_layers": self.skip_layers}
        for k in ("theta", "theta_left", "theta_right", "theta_mean", "theta_diff"):
            v = self.results[k][sel]
            v = v[np.isfinite(v)]
            s[k] = float(v.mean()) if len(v) else float("nan")
            s[f"{k}_std"] = float(v.std(ddof=1)) if len(v) > 1 else float("nan")
            s[f"{k}_err"] = s[f"{k}_std"] / math.sqrt(len(v)) if len(v) > 1 else float("nan")
        if s["n_frames"] == 1:          # one frame: the circle fit's own uncertainty
            s["theta_err"] = float(self.results.sigma_theta[sel][0])
        try:
            self.converged()
            s["converged"] = True
        except io.NotConvergedError as exc:
            s["converged"], s["converged_note"] = False, str(exc)
        self.results.summary = s

    def converged(self, n_last=None, atol_deg=None):
        """(mean, standard error) of theta over the last ``n_last`` frames;
        :class:`pylib.io.NotConvergedError` if they spread over more than ``atol_deg``."""
        return converged_mean(self.results.theta, n_last or min(self.n_last, len(self.results.theta)),
                              rtol=0.0, atol=self.atol_deg if atol_deg is None else atol_deg,
                              name="sessile contact angle")

    def not_converged(self):
        s = self.results.summary
        return None if s["converged"] else s["converged_note"]
