"""Young's angle on the plate and in the tube against the scene's size (issue 22; docs/calibration.md
"Young's angle: the sizes and the approach").

Reads the results of the ``young_plate_approach`` sweep (sessile drops: disc radius R0, gravity g,
the side the angle is approached from, ``alpha2_start``) and the ``young_tube_width`` sweep (tube
equilibria: width W, g, ``alpha2_start``).  One row a case: scene, size (R0 or W), g, approach,
the angle with its blocked error and steadiness.  Per scene, g and approach, the angle is
extrapolated to an infinite scene, linear in 1/size through the two sizes (a finite range of the
wall's and the liquid's forces, 3 h = 9 L0, shifts the angle of a scene by an amount ~ range/size):
the plate's and the tube's limits are the one Young angle they should share.  Writes
``young_sizes.csv`` / ``.json`` and ``young_sizes.png``.
"""
from __future__ import annotations

import os

import numpy as np

from ..io import read_csv, write_csv, write_json
from ..report import plots

# per scene: the results columns of its size, angle, blocked error and steadiness
SCENES = {"plate": ("R0", "theta", "theta_err", "steady"),
          "tube": ("W", "theta_mean", "theta_mean_err", "steady")}


def scene_rows(results_csv: str, scene: str) -> list:
    """The finished cases of one sweep's results table as rows of the Young table."""
    size, theta, err, steady = SCENES[scene]
    t = read_csv(results_csv)
    rows = []
    for k in range(len(t["case"])):
        if t["status"][k] != "DONE" or theta not in t:
            continue
        rows.append({"scene": scene, "size_mm": 1e3 * float(t[size][k]), "g": float(t["g"][k]),
                     "approach": "below" if float(t["alpha2_start"][k]) > 0 else "above",
                     "theta": float(t[theta][k]), "theta_err": float(t[err][k]),
                     "steady": t[steady][k] if steady in t else "", "case": t["case"][k]})
    return rows


def extrapolate(rows: list) -> list:
    """Per (scene, g, approach) with two or more sizes: the angle at 1/size = 0 (a straight line
    in 1/size, least squares), with the error from the points' blocked errors."""
    out = []
    for key in sorted({(r["scene"], r["g"], r["approach"]) for r in rows}):
        g = sorted((r for r in rows if (r["scene"], r["g"], r["approach"]) == key), key=lambda r: r["size_mm"])
        if len(g) < 2:
            continue
        x = np.array([1.0 / r["size_mm"] for r in g])
        y = np.array([r["theta"] for r in g])
        e = np.array([max(r["theta_err"], 1e-6) for r in g])
        A = np.vstack([np.ones_like(x), x]).T
        W = np.diag(1.0 / e ** 2)
        cov = np.linalg.inv(A.T @ W @ A)
        c0, c1 = cov @ A.T @ W @ y
        out.append({"scene": key[0], "g": key[1], "approach": key[2], "theta_inf": float(c0),
                    "theta_inf_err": float(np.sqrt(cov[0, 0])), "slope_deg_mm": float(c1),
                    "sizes_mm": [r["size_mm"] for r in g]})
    return out


def young_table(plate_root: str, tube_root: str, out: str) -> dict:
    """The table of the two sweeps under ``plate_root`` and ``tube_root`` (their results.csv),
    written to ``out``; returns the files."""
    rows = []
    for scene, root in (("plate", plate_root), ("tube", tube_root)):
        path = os.path.join(root, "results.csv")
        if not os.path.exists(path):
            raise FileNotFoundError(f"{path}: no results (run the sweep first)")
        rows += scene_rows(path, scene)
    if not rows:
        raise FileNotFoundError(f"{plate_root}, {tube_root}: no finished case with an angle")
    limits = extrapolate(rows)
    os.makedirs(out, exist_ok=True)
    cols = {k: [r[k] for r in rows] for k in rows[0]}
    files = {"csv": write_csv(os.path.join(out, "young_sizes.csv"), cols),
             "json": write_json(os.path.join(out, "young_sizes.json"), {"rows": rows, "limits": limits})}
    files["plot"] = plot_sizes(os.path.join(out, "young_sizes.png"), rows, limits)
    return files


def plot_sizes(path: str, rows: list, limits: list) -> str:
    fig, ax = plots.figure(size=(6.0, 4.2))
    style = {("plate", "above"): ("o", "C0"), ("plate", "below"): ("s", "C1"),
             ("tube", "above"): ("^", "C2"), ("tube", "below"): ("v", "C3")}
    for (scene, approach), (marker, color) in style.items():
        for g, fill in ((0.0, "none"), (9.8, color)):
            sel = [r for r in rows if r["scene"] == scene and r["approach"] == approach and r["g"] == g]
            if not sel:
                continue
            ax.errorbar([1.0 / r["size_mm"] for r in sel], [r["theta"] for r in sel],
                        yerr=[r["theta_err"] for r in sel], fmt=marker, color=color, mfc=fill,
                        label=f"{scene} ({'R0' if scene == 'plate' else 'W'}), from {approach}, g = {g:g}")
            lim = [m for m in limits if (m["scene"], m["approach"], m["g"]) == (scene, approach, g)]
            for m in lim:
                xs = np.array([0.0, max(1.0 / s for s in m["sizes_mm"])])
                ax.plot(xs, m["theta_inf"] + m["slope_deg_mm"] * xs, ":", color=color, lw=0.8)
    ax.set_xlabel("1 / size [1/mm] (plate: disc radius R0; tube: width W)")
    ax.set_ylabel("static angle [deg]")
    ax.set_xlim(left=0.0)
    ax.legend(fontsize=6.5)
    return plots.save(fig, path)


def summary_line(files: dict) -> str:
    import json
    d = json.load(open(files["json"]))
    lim = ", ".join(f"{m['scene']} g={m['g']:g} from {m['approach']}: {m['theta_inf']:.2f} +- {m['theta_inf_err']:.2f}"
                    for m in d["limits"])
    return f"young table: {len(d['rows'])} cases; infinite-size limits: {lim}"
