"""Shared matplotlib helpers (Agg backend: files only, no display).

Lengths are plotted in mm, times in ms; the helpers take SI values.
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..core.stats import smoothed_histogram  # noqa: E402

MM = 1e3
MS = 1e3


def figure(ncols: int = 1, nrows: int = 1, size=(5.0, 4.0)):
    """A figure and its axes (a flat list when more than one)."""
    fig, axes = plt.subplots(nrows, ncols, figsize=(size[0] * ncols, size[1] * nrows), squeeze=False)
    axes = list(axes.ravel())
    return fig, axes if len(axes) > 1 else axes[0]


def labels(ax, xlabel: str, ylabel: str, legend: float = 0):
    """Axis labels, and a legend of that font size if ``legend`` > 0."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if legend:
        ax.legend(fontsize=legend)


def unique_legend(ax, fontsize: float = 7):
    """A legend with each label once (plots that draw one point per run repeat labels)."""
    h, lab = ax.get_legend_handles_labels()
    seen = dict(zip(lab, h))
    ax.legend(seen.values(), seen.keys(), fontsize=fontsize)


def save(fig, path: str) -> str:
    """Write ``fig`` to ``path`` (PNG) and close it."""
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def series(path: str, t, curves: dict, ylabel: str, title: str = "", logy: bool = False):
    """Time series: ``curves`` maps a label to y values over ``t`` (s)."""
    fig, ax = figure()
    for label, y in curves.items():
        ax.plot(np.asarray(t) * MS, y, ".-", label=label, ms=3)
    ax.set_xlabel("t [ms]")
    ax.set_ylabel(ylabel)
    if logy:
        ax.set_yscale("log")
    if title:
        ax.set_title(title)
    if len(curves) > 1:
        ax.legend()
    return save(fig, path)


def lines(path: str, curves, xlabel: str, ylabel: str, size=(5.5, 4.2), hline=None,
          legend_size: int = 8) -> str:
    """Curves ``(x, y, format, keywords)`` on one axis (an optional dashed ``hline``)."""
    fig, ax = figure(size=size)
    for x, y, fmt, kw in curves:
        ax.plot(x, y, fmt, **kw)
    if hline is not None:
        ax.axhline(hline, color="k", ls="--", lw=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=legend_size)
    return save(fig, path)


def particles(ax, xy, values=None, label: str = "", cmap: str = "viridis", s: float = 2.0,
              color="0.6"):
    """Scatter of particles (mm), coloured by ``values`` with a colour bar if given."""
    xy = np.asarray(xy)
    if values is None:
        ax.scatter(xy[:, 0] * MM, xy[:, 1] * MM, s=s, c=color, linewidths=0)
    else:
        sc = ax.scatter(xy[:, 0] * MM, xy[:, 1] * MM, s=s, c=values, cmap=cmap, linewidths=0)
        ax.figure.colorbar(sc, ax=ax, label=label)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")


def quiver(ax, xy, v, every: int = 1, color="k"):
    """Velocity arrows (thesis Figs. 5.12, 6.8), every ``every``-th particle."""
    xy = np.asarray(xy)[::every]
    v = np.asarray(v)[::every]
    vmax = float(np.abs(v[:, :2]).max()) if len(v) else 0.0
    if vmax == 0.0:                                  # nothing moves: mark the particles
        ax.plot(xy[:, 0] * MM, xy[:, 1] * MM, ".", color=color, ms=1)
        ax.set_title("all velocities zero", fontsize=8)
    else:
        ax.quiver(xy[:, 0] * MM, xy[:, 1] * MM, v[:, 0], v[:, 1], color=color, angles="xy",
                  width=0.002)
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")


def frame_fields(path: str, liquid_xy, rho, pressure, solid_xy=None, title: str = ""):
    """Density and pressure of the liquid particles side by side (thesis Figs. 6.3, 6.5)."""
    fig, (a, b) = figure(2)
    for ax, val, lab in ((a, rho, "rho [kg/m3]"), (b, pressure, "P [Pa]")):
        if solid_xy is not None and len(solid_xy):
            particles(ax, solid_xy)
        particles(ax, liquid_xy, val, lab, cmap="coolwarm" if lab.startswith("P") else "viridis")
        if title:
            ax.set_title(title)
    return save(fig, path)


def velocity_field(path: str, liquid_xy, v, solid_xy=None, every: int = 1, title: str = ""):
    """Quiver plot of the liquid velocity (thesis Figs. 5.12, 6.8), solids in grey."""
    fig, ax = figure(size=(6.0, 6.0))
    if solid_xy is not None and len(solid_xy):
        particles(ax, solid_xy, s=1.0)
    quiver(ax, liquid_xy, v, every)
    if title:
        ax.set_title(title)
    return save(fig, path)


def density_histogram(path: str, x, y, xlabel: str, ylabel: str, curve=None, title: str = "",
                      bins=(60, 60), sigma: float = 1.5):
    """Smoothed density histogram (max 1) with an optional fitted curve ``(xc, yc, label)``."""
    H, xe, ye = smoothed_histogram(x, y, bins, sigma)
    fig, ax = figure(size=(5.5, 4.0))
    mesh = ax.pcolormesh(xe, ye, H.T, cmap="jet", shading="flat", vmin=0, vmax=1)
    fig.colorbar(mesh, ax=ax, label="relative data density")
    if curve is not None:
        xc, yc, label = curve
        ax.plot(xc, yc, "w-", lw=2, label=label)
        ax.legend(loc="upper left", fontsize=8)
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    return save(fig, path)
