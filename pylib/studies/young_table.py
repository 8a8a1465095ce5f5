"""Young's angle on the plate and in the tube against the scene's size, the alpha2 and the spacing
(docs/calibration.md "Young's angle: the sizes and the approach").

Reads the results tables of sweeps of sessile drops (inputs/sessile.in: disc radius R0; e.g.
``young_plate_approach``, ``young_plate_angles``, ``young_plate_fine``) and of tube equilibria
(inputs/tube.in: width W; ``young_tube_width``, ``young_tube_angles``, ``young_tube_fine``); each
sweep's scene is told by its size column.  One row a case: the wall (``wallbc`` and, with a core,
its ``h_c``: each wall is its own comparison), scene, size (R0 or W), L0, alpha2, the
liquid's av (a column of the sweep or the case's meta.json), g,
the side the angle is approached from (``alpha2_start`` > 0: from below), the angle with its
blocked error and steadiness.  From the rows:

- ``limits``: per scene, L0, alpha2, g and approach with two sizes or more, the angle extrapolated
  to an infinite scene, linear in 1/size (the angle of a scene shifts with its size in
  millimetres, the same at 5e-5 and 2.5e-5 m: docs/calibration.md): the plate's and the tube's
  limits are the one Young angle they should share;
- ``pairs``: per L0, alpha2, liquid (av) and g, the plate at its largest size against the tube at its largest
  (the mean over the approaches run, its error the larger of the blocked errors and half their
  spread; ``steady`` false if a case still drifts, a transient and not a static angle): the
  issue's plate-tube difference;
- ``spacings``: per scene, size, alpha2, g and approach run at two L0 or more, the angle at each.

A Young table's csv written before may be given among the sweeps' folders: its rows join the new
ones.  Where two folders hold the same case (scene, size, L0, alpha2, av, g, approach), the
later folder's row is kept.  Writes ``young_sizes.csv`` / ``.json`` and ``young_sizes.png`` (``--name``: another name).
"""
from __future__ import annotations

import json
import os

import numpy as np

from ..io import read_csv, write_csv, write_json
from ..report import plots

# per scene: the results columns of its size, angle, blocked error and steadiness
SCENES = {"plate": ("R0", "theta", "theta_err", "steady"),
          "tube": ("W", "theta_mean", "theta_mean_err", "steady")}


def scene_of(results_csv: str, table=None) -> str:
    """The scene of a sweep's results table, told by its size column (R0: plate, W: tube)."""
    t = table if table is not None else read_csv(results_csv)
    found = [scene for scene, cols in SCENES.items() if cols[0] in t]
    if len(found) != 1:
        raise ValueError(f"{results_csv}: not a plate (column R0) or a tube (column W) sweep's results")
    return found[0]


def liquid_av(t: dict, k: int, results_csv: str) -> float:
    """The liquid's artificial viscosity av of case ``k`` (its viscosity: a static angle must not
    depend on it, so each liquid is its own comparison): the sweep's column, else the case's
    meta.json (the decks' defaults differ: sessile.in 0.225, tube.in 0.9)."""
    if "av" in t:
        return float(t["av"][k])
    meta = os.path.join(str(t["case_dir"][k]), "meta.json") if "case_dir" in t else ""
    if meta and os.path.exists(meta):
        with open(meta) as fh:
            value = json.load(fh).get("av")
        if value is not None:
            return float(value)
    raise ValueError(f"{results_csv}: case {t['case'][k]} has no av (neither a column nor in its meta.json)")


def wall_of(t: dict, k: int) -> str:
    """The liquid-solid wall of case ``k``: its ``wallbc`` and, with a core, ``h_c`` (a wall and its
    core are one comparison; "" where the sweep names neither)."""
    if "wallbc" not in t:
        return ""
    core = float(t["wallcore"][k]) if "wallcore" in t else 0.0
    return f"{t['wallbc'][k]} h_c {float(t['wallcoreh'][k]):g}" if core > 0 and "wallcoreh" in t else str(t["wallbc"][k])


def scene_rows(results_csv: str, scene: str | None = None) -> list:
    """The finished cases of one sweep's results table as rows of the Young table."""
    t = read_csv(results_csv)
    scene = scene or scene_of(results_csv, t)
    size, theta, err, steady = SCENES[scene]
    missing = [c for c in ("L0", "alpha2", "g", "alpha2_start") if c not in t]
    if missing:
        raise ValueError(f"{results_csv}: no column {', '.join(missing)} (give them in the sweep's base or grid)")
    rows = []
    for k in range(len(t["case"])):
        if t["status"][k] != "DONE" or theta not in t:
            continue
        rows.append({"wall": wall_of(t, k), "scene": scene, "size_mm": 1e3 * float(t[size][k]), "L0": float(t["L0"][k]),
                     "alpha2": float(t["alpha2"][k]), "av": liquid_av(t, k, results_csv), "g": float(t["g"][k]),
                     "approach": "below" if float(t["alpha2_start"][k]) > 0 else "above",
                     "theta": float(t[theta][k]), "theta_err": float(t[err][k]),
                     "steady": t[steady][k] if steady in t else "", "case": t["case"][k]})
    return rows


def grouped(rows: list, key: tuple) -> dict:
    """The rows by their values of the columns ``key``, in the keys' sorted order."""
    out = {}
    for r in rows:
        out.setdefault(tuple(r[c] for c in key), []).append(r)
    return dict(sorted(out.items()))


LIMIT_KEY = ("wall", "scene", "L0", "alpha2", "av", "g", "approach")


def extrapolate(rows: list) -> list:
    """Per (scene, L0, alpha2, av, g, approach) with two or more sizes: the angle at 1/size = 0
    (a straight line in 1/size, least squares), with the error from the points' blocked errors."""
    out = []
    for key, group in grouped(rows, LIMIT_KEY).items():
        g = sorted(group, key=lambda r: r["size_mm"])
        if len(g) < 2:
            continue
        x = np.array([1.0 / r["size_mm"] for r in g])
        y = np.array([r["theta"] for r in g])
        e = np.array([max(r["theta_err"], 1e-6) for r in g])
        A = np.vstack([np.ones_like(x), x]).T
        W = np.diag(1.0 / e ** 2)
        cov = np.linalg.inv(A.T @ W @ A)
        c0, c1 = cov @ A.T @ W @ y
        out.append({**dict(zip(LIMIT_KEY, key)), "theta_inf": float(c0),
                    "theta_inf_err": float(np.sqrt(cov[0, 0])), "slope_deg_mm": float(c1),
                    "sizes_mm": [r["size_mm"] for r in g]})
    return out


def largest(rows: list) -> dict:
    """The angle of the largest of ``rows`` (one scene): the mean over the approaches run at that
    size, its error the larger of the blocked errors and half the approaches' spread."""
    top = max(r["size_mm"] for r in rows)
    sel = [r for r in rows if r["size_mm"] == top]
    th = [r["theta"] for r in sel]
    err = max(max(r["theta_err"] for r in sel), 0.5 * (max(th) - min(th)))
    return {"size_mm": top, "theta": float(np.mean(th)), "theta_err": float(err),
            "approaches": sorted(r["approach"] for r in sel),
            "steady": all(r["steady"] == "steady" for r in sel)}


PAIR_KEY = ("wall", "L0", "alpha2", "av", "g")


def pairs(rows: list) -> list:
    """Per (L0, alpha2, av, g) with both scenes: the plate at its largest size against the tube at
    its largest, and their difference."""
    out = []
    for key, group in grouped(rows, PAIR_KEY).items():
        by = {sc: [r for r in group if r["scene"] == sc] for sc in SCENES}
        if not all(by.values()):
            continue
        p, t = largest(by["plate"]), largest(by["tube"])
        out.append({**dict(zip(PAIR_KEY, key)), "plate": p, "tube": t,
                    "difference": p["theta"] - t["theta"],
                    "difference_err": float(np.hypot(p["theta_err"], t["theta_err"]))})
    return out


SPACING_KEY = ("wall", "scene", "size_mm", "alpha2", "av", "g", "approach")


def spacings(rows: list) -> list:
    """Per (scene, size, alpha2, av, g, approach) run at two L0 or more: the angle at each L0."""
    out = []
    for key, group in grouped(rows, SPACING_KEY).items():
        sel = sorted(group, key=lambda r: -r["L0"])
        if len({r["L0"] for r in sel}) < 2:
            continue
        out.append({**dict(zip(SPACING_KEY, key)), "L0": [r["L0"] for r in sel],
                    "theta": [r["theta"] for r in sel], "theta_err": [r["theta_err"] for r in sel],
                    "change": sel[-1]["theta"] - sel[0]["theta"]})
    return out


#: what makes two rows the same case: a later folder's row replaces an earlier one's
CASE_KEY = ("wall", "scene", "size_mm", "L0", "alpha2", "av", "g", "approach")
ROW_FLOATS = ("size_mm", "L0", "alpha2", "av", "g", "theta", "theta_err")


def table_rows(young_csv: str) -> list:
    """The rows of a Young table written before (its ``young_*.csv``), to be joined with new sweeps."""
    t = read_csv(young_csv)
    missing = [c for c in ("scene", "approach", "steady", "case") + ROW_FLOATS if c not in t]
    if missing:
        raise ValueError(f"{young_csv}: not a Young table (no column {', '.join(missing)})")
    def wall(k):    # a csv's empty cell reads back as NaN
        w = t["wall"][k] if "wall" in t else ""
        return "" if isinstance(w, float) and w != w else str(w)
    return [{"wall": wall(k), "scene": str(t["scene"][k]), "size_mm": float(t["size_mm"][k]), "L0": float(t["L0"][k]),
             "alpha2": float(t["alpha2"][k]), "av": float(t["av"][k]), "g": float(t["g"][k]), "approach": str(t["approach"][k]),
             "theta": float(t["theta"][k]), "theta_err": float(t["theta_err"][k]),
             "steady": str(t["steady"][k]), "case": str(t["case"][k])} for k in range(len(t["case"]))]


def young_table(roots, out: str, name: str = "young_sizes") -> dict:
    """The table of the sweeps under ``roots`` (each a plate or a tube sweep's folder with its
    results.csv, or a Young table's csv written before), written to ``out`` as ``name``.csv,
    .json and .png; returns the files."""
    rows = []
    for root in roots:
        if str(root).endswith(".csv") and os.path.isfile(root):
            rows += table_rows(root)
            continue
        path = os.path.join(root, "results.csv")
        if not os.path.exists(path):
            raise FileNotFoundError(f"{path}: no results (run the sweep first)")
        rows += scene_rows(path)
    if not rows:
        raise FileNotFoundError(f"{', '.join(map(str, roots))}: no finished case with an angle")
    rows = list({tuple(r[c] for c in CASE_KEY): r for r in rows}.values())    # a later folder's case wins
    limits, pair_rows = extrapolate(rows), pairs(rows)
    os.makedirs(out, exist_ok=True)
    cols = {k: [r[k] for r in rows] for k in rows[0]}
    files = {"csv": write_csv(os.path.join(out, f"{name}.csv"), cols),
             "json": write_json(os.path.join(out, f"{name}.json"),
                                {"rows": rows, "limits": limits, "pairs": pair_rows, "spacings": spacings(rows)})}
    files["plot"] = plot_sizes(os.path.join(out, f"{name}.png"), rows, limits, pair_rows)
    return files


def plot_sizes(path: str, rows: list, limits: list, pair_rows: list) -> str:
    """Left: the angle against 1/size, per scene, approach and g (filled: with gravity), of the
    (L0, alpha2, av) run at the most sizes; right: the plate's angle against the tube's at their
    largest sizes (``pairs``) with the issue's +- 2 deg band."""
    fig, (ax, bx) = plots.figure(ncols=2, size=(5.3, 4.3))
    style = {("plate", "above"): ("o", "C0"), ("plate", "below"): ("s", "C1"),
             ("tube", "above"): ("^", "C2"), ("tube", "below"): ("v", "C3")}
    # the size study: the (L0, alpha2, av) run at the most sizes and cases; the others are in the pairs
    groups = grouped(rows, ("wall", "L0", "alpha2", "av"))
    grp = min(groups, key=lambda k: (-len({(r["scene"], r["size_mm"]) for r in groups[k]}), -len(groups[k])))
    for (scene, approach), (marker, color) in style.items():
        for g, fill in ((0.0, "none"), (9.8, color)):
            sel = [r for r in groups[grp] if (r["scene"], r["approach"], r["g"]) == (scene, approach, g)]
            if not sel:
                continue
            ax.errorbar([1.0 / r["size_mm"] for r in sel], [r["theta"] for r in sel],
                        yerr=[r["theta_err"] for r in sel], fmt=marker, color=color, mfc=fill,
                        label=f"{scene} ({'R0' if scene == 'plate' else 'W'}), from {approach}, g = {g:g}")
            for m in limits:
                if tuple(m[c] for c in LIMIT_KEY) == (grp[0], scene) + grp[1:] + (g, approach):
                    xs = np.array([0.0, max(1.0 / s for s in m["sizes_mm"])])
                    ax.plot(xs, m["theta_inf"] + m["slope_deg_mm"] * xs, ":", color=color, lw=0.8)
    ax.set_title(f"against size: {grp[0]} L0 = {grp[1]:g} m, alpha2 = {grp[2]:g} J, av = {grp[3]:g}", fontsize=8)
    ax.set_xlabel("1 / size [1/mm] (plate: disc radius R0; tube: width W)")
    ax.set_ylabel("static angle [deg]")
    ax.set_xlim(left=0.0)
    ax.legend(fontsize=6.5)
    pr = pair_rows
    for q in pr:
        bx.errorbar(q["tube"]["theta"], q["plate"]["theta"], xerr=q["tube"]["theta_err"],
                    yerr=q["plate"]["theta_err"], fmt=("o" if q["L0"] >= 5e-5 else "D") if q["av"] >= 0.5 else "s",
                    mfc="none" if q["g"] == 0 else None,
                    color="k" if q["plate"]["steady"] and q["tube"]["steady"] else "C3",
                    label=f"L0 {q['L0']:g} m, av {q['av']:g}, g = {q['g']:g}"
                          + ("" if q["plate"]["steady"] and q["tube"]["steady"] else " (transient)"))
    if pr:
        lo = min(min(q["tube"]["theta"], q["plate"]["theta"]) for q in pr) - 5
        hi = max(max(q["tube"]["theta"], q["plate"]["theta"]) for q in pr) + 5
        xs = np.array([lo, hi])
        bx.plot(xs, xs, "-", color="0.5", lw=0.8)
        bx.fill_between(xs, xs - 2, xs + 2, color="0.9", label="+- 2 deg")
        handles, labels = bx.get_legend_handles_labels()
        keep = dict(zip(labels, handles))
        bx.legend(keep.values(), keep.keys(), fontsize=6.5)
    bx.set_xlabel("tube (largest W) [deg]")
    bx.set_ylabel("plate (largest R0) [deg]")
    bx.set_title("one alpha2, two scenes", fontsize=9)
    return plots.save(fig, path)


def summary_line(files: dict) -> str:
    d = json.load(open(files["json"]))
    lim = ", ".join(f"{m['scene']} L0 {m['L0']:g} alpha2 {m['alpha2']:g} av {m['av']:g} g={m['g']:g} from {m['approach']}: {m['theta_inf']:.2f} +- {m['theta_inf_err']:.2f}"
                    for m in d["limits"])
    pr = ", ".join(f"L0 {q['L0']:g} alpha2 {q['alpha2']:g} av {q['av']:g} g={q['g']:g}: plate {q['plate']['theta']:.2f} - tube "
                   f"{q['tube']['theta']:.2f} = {q['difference']:+.2f} +- {q['difference_err']:.2f}" for q in d["pairs"])
    return f"young table: {len(d['rows'])} cases; infinite-size limits: {lim}; plate - tube: {pr}"
