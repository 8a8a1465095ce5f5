"""Dynamic contact angle in the capillary tube (thesis Chapter 5, Figs. 5.1-5.12).

Per frame :class:`TubeMeniscus`

1-4 are :func:`pylib.core.meniscus.meniscus` (shared with the capillary rise's slot):

1. takes the liquid column (largest connected piece) and, between the inner wall surfaces
   minus ``skip_layers`` L0 on each side (Sec. 5.1: "the first three layers of liquid
   particles adjacent to the solid wall are neglected"), finds its free surface on columns
   half a spacing apart: where the liquid indicator, the particles' areas m / rho smoothed
   by a Wendland kernel over 1.5 spacings, is 1/2 (:func:`pylib.core.surface.indicator_heights`:
   no picking of top particles, no half-spacing offset, the equal-area plane of a flat
   surface whatever the lattice's phase or jitter, and blind to the layering of the liquid
   more than 3 spacings under the surface, which moved a strip count by up to 10 deg on
   the tube's real meniscus);
2. fits a circle to it (a polynomial y(x) of degree ``poly_deg`` is the fallback, and is
   always reported as ``theta_*_poly``);
3. the contact angle on each wall is the angle between the tangent to the meniscus at the
   wall and the wall, inside the liquid (Fig. 5.1): 90 deg for a flat meniscus, below 90
   for a wetting one (for which cos(theta) = W / 2R); a circle that falls short of a wall
   by less than a spacing meets it tangentially (0 or 180 deg);
4. the contact-line height is the height of that surface circle at the walls (of the
   polynomial when it is the fallback).

After the frame loop the contact-line speed ``v_t`` is the time derivative of the mean
contact-line height, from a local straight-line fit over ``window`` frames
(:func:`contact_line_speed`), and ``Ca = eta |v_t| / gamma`` with meta ``eta`` and ``gamma``
(Sec. 5.1: "Ca is only controlled by the triple-line region velocity, v_t"): the thesis's
*instantaneous* Ca of every frame.  Over the averaging window (``t_start`` on, by default
the last third of the run) the summary gives the dynamic angle with the standard error of
its mean from blocking (:func:`pylib.core.stats.blocking`: frames are correlated), the
steadiness of the angle (:func:`pylib.core.stats.steadiness`: the slope over the window
within 3 of its standard errors, else ``'transient'``), the *mean* contact-line speed (the
slope of the contact-line height over the window) and its Ca, and the liquid's noise: per
frame the rms and median speed of the liquid about its local mean flow (cells of 3 spacings),
and the column's mean vertical velocity against the substrate's (``Ca_noise = eta rms / gamma``).

:func:`dynamic_angle_histogram` makes the smoothed density histogram of (log10 Ca,
|cos th_d - cos th_s|) with the power-law fit (Eq. 2.9, Figs. 5.4, 5.7); :mod:`pylib.report.tube`
draws it and the velocity field (Fig. 5.12).
"""
from __future__ import annotations

import math

import numpy as np

from ..core import fit as fitting
from ..core import geometry, stats, surface
from ..core.stats import DRIFT_TOLERANCE, angle_steadiness, smoothed_histogram, time_or_auto
from ..core.meniscus import (contact_line_speed, meniscus, meniscus_angles,  # noqa: F401 (tube.meniscus_angles ...)
                             meniscus_surface)
from .base import DumpAnalysis

_KEYS = ("time", "step", "theta_left", "theta_right", "theta_mean", "theta_left_poly",
         "theta_right_poly", "method", "R", "h_left", "h_right", "h_cl", "substrate_y",
         "n_points", "rms", "v_column", "v_substrate", "noise_rms", "noise_median",
         "x_left_line", "x_right_line", "wall_gap_left", "wall_gap_right")
#: a column farther than this (L0) from a wall over the middle of its height has left that wall:
#: its meniscus does not meet it, and its angle is not a contact angle
DETACHED_GAP = 2.5


def middle_band(xy) -> tuple:
    """The heights from a quarter to 60 % of the column: clear of the substrate's corner and of
    the meniscus."""
    lo, hi = xy[:, 1].min(), xy[:, 1].max()
    return lo + 0.25 * (hi - lo), lo + 0.6 * (hi - lo)


def liquid_wall_lines(liquid_xy, area, x_left: float, x_right: float, L0: float):
    """The liquid's own boundary along the two walls (:func:`pylib.core.surface.liquid_boundary`)
    over the middle of the column's height (from a quarter to 60% of it: clear of the substrate's
    corner and of the meniscus); a wall whose line cannot be measured keeps its nominal surface."""
    xy = np.asarray(liquid_xy, dtype=float)[:, :2]
    band = middle_band(xy)
    left = surface.liquid_boundary(xy, area, band, 0, -1, L0)
    right = surface.liquid_boundary(xy, area, band, 0, +1, L0)
    return (left if math.isfinite(left) else x_left), (right if math.isfinite(right) else x_right)


def wall_gaps(liquid_xy, x_left: float, x_right: float, L0: float) -> tuple:
    """The column's distance (L0) from each wall's nominal surface over the middle of its height
    (the band of :func:`liquid_wall_lines`): ~0.5-1.5 for a liquid on its walls, more for one
    that has left them."""
    xy = np.asarray(liquid_xy, dtype=float)[:, :2]
    lo, hi = middle_band(xy)
    band = xy[(xy[:, 1] >= lo) & (xy[:, 1] <= hi), 0]
    if not band.size:
        return float("nan"), float("nan")
    return float((band.min() - x_left) / L0), float((x_right - band.max()) / L0)


def liquid_noise(x, v, L0: float, v_substrate=None, cell: float = 3.0) -> dict:
    """The liquid's velocity noise in one frame: ``noise_rms`` and ``noise_median`` of the
    speed about the local mean flow (the mean velocity of square cells of ``cell`` spacings,
    each particle's own contribution left out, so that a shear flow is not counted as
    noise), the column's mean vertical velocity ``v_column`` and the substrate's
    ``v_substrate`` (NaN without a substrate)."""
    x = np.asarray(x, dtype=float)[:, :2]
    v = np.asarray(v, dtype=float)[:, :2]
    size = cell * L0
    ij = np.floor((x - x.min(axis=0)) / size).astype(int)
    key = ij[:, 0] * (ij[:, 1].max() + 1) + ij[:, 1]
    _, inv, count = np.unique(key, return_inverse=True, return_counts=True)
    sums = np.zeros((len(count), 2))
    np.add.at(sums, inv, v)
    n = count[inv]
    ok = n > 1
    local = (sums[inv][ok] - v[ok]) / (n[ok] - 1)[:, None]    # the other particles of the cell
    speed = np.hypot(*(v[ok] - local).T)
    # v - mean(others) has variance s^2 (1 + 1/(n-1)): back to the particles' own spread s
    speed = speed / np.sqrt(1.0 + 1.0 / (n[ok] - 1))
    vs = float(np.asarray(v_substrate, dtype=float)[:, 1].mean()) if v_substrate is not None else float("nan")
    return {"noise_rms": float(np.sqrt((speed ** 2).mean())) if ok.any() else float("nan"),
            "noise_median": float(np.median(speed)) if ok.any() else float("nan"),
            "v_column": float(v[:, 1].mean()), "v_substrate": vs}


def window_statistics(values, name: str) -> dict:
    """Mean, standard deviation and the standard error of the mean of a correlated series:
    from blocking (Flyvbjerg-Petersen) where the series is long enough for its plateau, else
    std sqrt(2 tau_int / n) with the integrated autocorrelation time (never below the plain
    std / sqrt(n)); ``<name>_err_method`` says which."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    n = len(v)
    out = {name: float(v.mean()) if n else float("nan"),
           f"{name}_std": float(v.std(ddof=1)) if n > 1 else float("nan"),
           f"{name}_err": float("nan"), f"{name}_err_method": "none"}
    if n < 2:
        return out
    sem = float(stats.blocked_sem(v)) if n >= 32 else float("nan")
    if math.isfinite(sem):
        out[f"{name}_err"], out[f"{name}_err_method"] = sem, "blocking"
    else:
        tau = stats.autocorrelation_time(v) if n >= 8 and np.ptp(v) > 0 else 0.5
        g = max(2.0 * tau, 1.0)
        out[f"{name}_err"] = out[f"{name}_std"] * math.sqrt(g / n)
        out[f"{name}_err_method"] = "autocorrelation"
    return out


def mean_contact_line_speed(t, h, eta, gamma) -> dict:
    """The mean contact-line speed over the window, the slope of a straight line through the
    contact-line heights (unbiased by stick-slip), and its Ca."""
    t = np.asarray(t, dtype=float)
    h = np.asarray(h, dtype=float)
    ok = np.isfinite(t) & np.isfinite(h)
    if ok.sum() < 3 or np.ptp(t[ok]) == 0:
        return {"v_cl": float("nan"), "Ca_mean": float("nan")}
    slope = float(np.polyfit(t[ok], h[ok], 1)[0])
    return {"v_cl": slope, "Ca_mean": eta * abs(slope) / gamma if eta and gamma else float("nan")}



class TubeMeniscus(DumpAnalysis):
    """Meniscus, dynamic contact angles, contact-line speed and Ca per frame in the tube.

    meta.json keys read: ``L0``, ``liquid_types``, ``x_wall_left``, ``x_wall_right``,
    ``substrate_type``, ``skip_layers`` (default 3), ``U``, ``direction``, ``eta`` and
    ``gamma`` (for Ca; null gives NaN).

    Parameters: ``theta_s`` (quasi-static angle, deg, from :func:`quasi_static_angle` of a
    very slow run, or given) enables ``cos_diff``; ``window`` (frames) smooths v_t;
    ``smoothing`` (L0 units, the surface's kernel), ``poly_deg``, ``link`` (L0 units,
    clustering), ``t_start``.

    ``results`` per frame: ``time``, ``step``, ``theta_left``, ``theta_right``,
    ``theta_mean``, ``theta_left_poly``, ``theta_right_poly``, ``method`` ('circle'/'poly'),
    ``R``, ``h_left``, ``h_right``, ``h_cl``, ``substrate_y``, ``n_points``, ``rms``,
    ``v_t``, ``Ca``, ``cos_diff`` (if theta_s), ``cos_diff_sb`` (Seebergh-Berg);
    ``summary`` (means at t >= t_start, the power-law fits when theta_s is known)."""
    scene = "tube"
    help = "capillary tube: dynamic contact angles, v_t, Ca, power-law histogram"
    needs_velocity = True
    columns = ()
    optional_columns = ("c_rho",)

    def __init__(self, dump, theta_s=None, window: int = 5, smoothing: float = 1.5, poly_deg: int = 2,
                 link: float = 1.5, t_start=None, meta=None, theta_s_from=None,
                 drift_tolerance: float = DRIFT_TOLERANCE, wall_line: str = "nominal", skip_layers=None,
                 **kwargs):
        super().__init__(dump, meta=meta, **kwargs)
        if wall_line not in ("nominal", "liquid"):
            raise ValueError(f"tube: wall_line must be 'nominal' or 'liquid', not {wall_line!r}")
        self.wall_line = wall_line
        self.x_left = self.meta_value("x_wall_left", kind=float)
        self.x_right = self.meta_value("x_wall_right", kind=float)
        self.skip_layers = (self.meta_value("skip_layers", 3, kind=float) if skip_layers is None
                            else float(skip_layers))
        if self.skip_layers < 0:
            raise ValueError(f"tube: skip_layers must be >= 0, not {self.skip_layers}")
        self.substrate_type = self.meta.get("substrate_type")
        self.theta_s_source = None
        if theta_s is None and theta_s_from:
            self.theta_s_source = dict(quasi_static_angle(self.source(theta_s_from), t_start=t_start or 0.0),
                                       run_dir=theta_s_from)
            theta_s = self.theta_s_source["theta_mean"]
        self.theta_s, self.window, self.smoothing = theta_s, window, smoothing
        self.poly_deg, self.link, self.t_start = poly_deg, link, t_start
        self.drift_tolerance = drift_tolerance

    @classmethod
    def add_arguments(cls, p):
        p.add_argument("--t-start", type=time_or_auto, default=None,
                       help="average from this time (s), or 'auto': from the start of the angle's "
                            "plateau (Chodera 2016); default: the last third of the run")
        p.add_argument("--theta-s", type=float, help="quasi-static angle, deg")
        p.add_argument("--theta-s-from", metavar="SLOW_RUN_DIR",
                       help="take the quasi-static angle from a very slow run")
        p.add_argument("--window", type=int, default=5, help="frames of the v_t smoothing")
        p.add_argument("--wall-line", choices=("nominal", "liquid"), default="nominal",
                       help="the wall lines the angles are measured against: the walls' nominal "
                            "surfaces (default) or the liquid's own boundary along them (x_left_line, "
                            "x_right_line; docs/calibration.md 'Wetting')")
        p.add_argument("--skip-layers", type=float,
                       help="liquid layers next to each wall left out of the meniscus fit (default: "
                            "meta.json's, 3); a static meniscus that rises only a few spacings reads "
                            "differently with each (docs/calibration.md 'Young's angle')")
        p.add_argument("--drift-tolerance", type=float, default=DRIFT_TOLERANCE,
                       help="deg: a drift of the angle over the window below this counts as steady "
                            "(default %(default)s: a margin; repeats agree within 0.01 deg, docs/tube.md 'Repeats')")

    def _prepare(self):
        self._rows = {k: [] for k in _KEYS}

    def _analyse(self, frame):
        liq = self.liquid(frame)
        col = liq.select(geometry.largest_cluster(liq.x, self.link * self.L0))
        xl, xr = self.x_left, self.x_right
        gaps = wall_gaps(col.x, xl, xr, self.L0)
        if self.wall_line == "liquid":
            xl, xr = liquid_wall_lines(col.x, self.areas(col), xl, xr, self.L0)
        a = meniscus(col.x, self.areas(col), xl, xr, self.L0, self.skip_layers,
                     self.poly_deg, self.smoothing)
        a.update(x_left_line=xl, x_right_line=xr)
        a["wall_gap_left"], a["wall_gap_right"] = gaps
        sub = frame.types == self.substrate_type if self.substrate_type is not None else None
        a.update(time=frame.time, step=frame.step,
                 substrate_y=float(frame.x[sub, 1].mean()) if sub is not None and sub.any() else float("nan"))
        a.update(liquid_noise(col.x, col.v, self.L0, frame.v[sub] if sub is not None and sub.any() else None))
        for k in _KEYS:
            self._rows[k].append(a[k])

    def window_start(self, time, theta) -> float:
        """The averaging window's start (:func:`pylib.core.stats.window_start`): ``t_start`` (s),
        'auto' (the angle's plateau) or None (the last third of the run)."""
        return stats.window_start(time, theta, self.t_start, self.drift_tolerance)

    def _conclude(self):
        r = self.results
        for k, v in self._rows.items():
            r[k] = np.asarray(v) if k == "method" else np.asarray(v, dtype=float)
        r.v_t = contact_line_speed(r.time, r.h_cl, self.window)
        eta, gamma = self.meta.get("eta"), self.meta.get("gamma")
        r.Ca = eta * np.abs(r.v_t) / gamma if eta and gamma else np.full_like(r.v_t, np.nan)
        t_start = self.window_start(r.time, r.theta_mean)
        sel = r.time >= t_start
        s = {"direction": self.meta.get("direction"), "U": self.meta.get("U"), "eta": eta,
             "gamma": gamma, "theta_s": self.theta_s, "n_frames": int(sel.sum()),
             "t_start": float(t_start), "window": self.window,
             "n_poly_fallback": int((r.method[sel] == "poly").sum())}
        for k in ("theta_left", "theta_right", "theta_mean", "v_t", "Ca", "noise_rms", "noise_median"):
            s.update(window_statistics(r[k][sel], k))
        s.update(angle_steadiness(r.time[sel], r.theta_mean[sel], self.drift_tolerance))
        gap = np.fmax(r.wall_gap_left[sel], r.wall_gap_right[sel])
        s["n_detached"] = int((gap > DETACHED_GAP).sum())
        if s["n_detached"]:
            s["steady"] = "detached"
            s["note_detached"] = (f"{s['n_detached']} of the window's {int(sel.sum())} frames have no liquid within "
                                  f"{DETACHED_GAP:g} L0 of a wall over the middle of the column (up to "
                                  f"{np.nanmax(gap):.1f} L0): the column left the wall, and its angle is not a contact angle")
        s.update(mean_contact_line_speed(r.time[sel], r.h_cl[sel], eta, gamma))
        dv = r.v_column[sel] - r.v_substrate[sel]
        s["column_minus_substrate"] = float(stats.nanmean(dv))
        s["column_minus_substrate_max"] = float(np.nanmax(np.abs(dv))) if np.isfinite(dv).any() else float("nan")
        s["Ca_noise"] = eta * s["noise_rms"] / gamma if eta and gamma else float("nan")
        if not (eta and gamma):
            s["note"] = "meta.json eta or gamma is null: Ca is NaN (run the calibrations first)"
        if self.theta_s is not None:
            r.cos_diff = fitting.cos_difference(r.theta_mean, self.theta_s)
            r.cos_diff_sb = fitting.cos_difference(r.theta_mean, self.theta_s, "seebergh_berg")
            for form in ("eq2.9", "seebergh_berg"):
                ok = sel & np.isfinite(r.Ca) & (r.Ca > 0)
                try:
                    s[f"fit_{form}"] = fitting.fit_dynamic_angle(r.Ca[ok], r.theta_mean[ok],
                                                                 self.theta_s, form).as_dict()
                except (ValueError, np.linalg.LinAlgError):
                    s[f"fit_{form}"] = None
        r.summary = s

    def table(self) -> dict:
        """The per-frame columns (as written to tube_meniscus.csv)."""
        keys = list(_KEYS) + ["v_t", "Ca"] + (["cos_diff", "cos_diff_sb"] if self.theta_s is not None else [])
        return {k: self.results[k] for k in keys}


def quasi_static_angle(dump, t_start: float = 0.0, **kwargs) -> dict:
    """The quasi-static angle from a very slow run (Sec. 5.3: 2e-5 mm/s): the time-averaged
    ``theta_mean`` (and left/right) of :class:`TubeMeniscus` over frames at t >= t_start."""
    s = TubeMeniscus(dump, t_start=t_start, **kwargs).run().results.summary
    return {k: s[k] for k in ("theta_mean", "theta_mean_err", "theta_left", "theta_right", "n_frames")}


def dynamic_angle_histogram(ca, theta_d, theta_s: float, form: str = "eq2.9", bins=(60, 60),
                            sigma: float = 1.5):
    """Smoothed density histogram of (log10 |Ca|, |cos th_d - cos th_s|) (max 1, thesis
    Figs. 5.4, 5.7) and the power-law fit of Eq. 2.9 (or Seebergh-Berg).

    Returns ``(H, log10_ca_edges, y_edges, fit)``; H[i, j] for Ca bin i, y bin j."""
    ca = np.abs(np.asarray(ca, dtype=float))
    y = fitting.cos_difference(theta_d, theta_s, form)
    ok = np.isfinite(ca) & (ca > 0) & np.isfinite(y)
    fit = fitting.fit_dynamic_angle(ca[ok], np.asarray(theta_d, dtype=float)[ok], theta_s, form)
    H, xe, ye = smoothed_histogram(np.log10(ca[ok]), y[ok], bins, sigma)
    return H, xe, ye, fit
