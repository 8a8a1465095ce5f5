"""Collecting a sweep (no LAMMPS): one row per case - its variables, status and the summary
numbers of its analysis - into ``<root>/results.csv`` and ``results.json``.

A case's analysis is the measurement of its scene (:func:`pylib.measure.analyse` with the
sweep's ``analysis_params``), its files written by :func:`pylib.report.write` into
``<case>/analysis/``; the summary is cached in ``<case>/analysis/sweep_analysis.json``
(reused while newer than ``DONE`` and made with the same parameters).
"""
from __future__ import annotations

import csv
import json
import os

from .. import report
from ..io import write_json
from ..measure import analyse
from .definition import Case, Sweep, lammps_value
from .status import DONE, read_status


def flatten(summary: dict, prefix: str = "") -> dict:
    """Nested summary dicts as one level (``fit_eq2.9.A``); lists as JSON text."""
    out = {}
    for k, v in summary.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, f"{key}."))
        elif isinstance(v, (list, tuple)):
            out[key] = json.dumps(v)
        else:
            out[key] = v
    return out


def analysis_cache_path(case: Case) -> str:
    """Where :func:`analyse_case` keeps a case's summary."""
    return os.path.join(case.out, "analysis", "sweep_analysis.json")


def analyse_case(case: Case, analysis, params=None, reanalyse: bool = False, dump: str | None = None) -> dict:
    """The analysis summary of a finished case folder: the measurement of scene ``analysis``
    with keyword ``params`` on the case's file ``dump`` (default: the scene's own), its files
    written into ``<case>/analysis/`` (or, for a
    callable, ``analysis(run_dir)``).  A scene's summary is kept in
    ``<case>/analysis/sweep_analysis.json`` and reused while it is newer than ``DONE`` and
    was made with the same parameters."""
    if callable(analysis):
        return dict(analysis(case.out))
    params = dict(params or {})
    cache = analysis_cache_path(case)
    key = {"scene": analysis, "params": params}
    if dump:
        key["dump"] = dump
    if not reanalyse and os.path.exists(cache) and \
            os.path.getmtime(cache) >= os.path.getmtime(case.path(DONE)):
        with open(cache) as fh:
            cached = json.load(fh)
        if cached.get("key") == key:
            return cached["summary"]
    result = analyse(analysis, case.out, dump=os.path.join(case.out, dump) if dump else None, **params)
    report.write(result)
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    write_json(cache, {"key": key, "summary": result.results.summary})
    with open(cache) as fh:
        return json.load(fh)["summary"]     # the same plain values as a cached read


def case_row(sweep: Sweep, case: Case, reanalyse: bool = False) -> dict:
    """One row of the results table: case, status, wall time, error, variables, summary."""
    record = read_status(case) or {}
    row = {"case": case.name, "status": record.get("status", "pending").upper(),
           "wall_time": record.get("wall_time"), "error": record.get("error")}
    row.update({k: v for k, v in case.variables.items() if k != "out"})
    row["case_dir"] = case.out
    if sweep.analysis and record.get("status") == "done":
        try:
            summary = flatten(analyse_case(case, sweep.analysis, sweep.analysis_params, reanalyse,
                                               sweep.analysis_dump))
        except Exception as exc:   # one bad case must not hide the others' rows
            row["analysis_error"] = f"{type(exc).__name__}: {exc}"
        else:
            add_summary(row, summary, analysis_label(sweep.analysis))
    return row


def add_summary(row: dict, summary: dict, label: str) -> None:
    """Add the summary numbers to ``row``; a key the row already has (a case variable the
    analysis reports back, e.g. the tube's ``U``) is left out if the values agree and
    added as ``<label>.<key>`` if they do not."""
    for key, value in summary.items():
        if key not in row:
            row[key] = value
        elif lammps_value(value) != lammps_value(row[key]):
            row[f"{label}.{key}"] = value


def analysis_label(analysis) -> str | None:
    """A scene name, or the name of an analysis callable."""
    if analysis is None or isinstance(analysis, str):
        return analysis
    return getattr(analysis, "__name__", "analysis")


def write_table(path: str, rows: list) -> str:
    """``rows`` (dicts) as a CSV whose columns are the union of their keys."""
    columns = list(dict.fromkeys(k for row in rows for k in row))
    with open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, columns)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: _csv_value(row.get(k)) for k in columns})
    return path


def _csv_value(value):
    """Empty for None, floats at full precision (``repr``), the rest as is."""
    if value is None:
        return ""
    return repr(value) if isinstance(value, float) else value


def collect(sweep: Sweep, reanalyse: bool = False, quiet: bool = True) -> list:
    """One row per case (variables + status + analysis summary numbers) written to
    ``<root>/results.csv`` and ``<root>/results.json``; returns the rows. Does not run LAMMPS."""
    from tqdm import tqdm

    rows = [case_row(sweep, case, reanalyse)
            for case in tqdm(sweep.cases, desc=f"collect {sweep.name}", unit="case", disable=quiet)]
    os.makedirs(sweep.root, exist_ok=True)
    write_table(os.path.join(sweep.root, "results.csv"), rows)
    write_json(os.path.join(sweep.root, "results.json"),
               {"sweep": sweep.name, "analysis": analysis_label(sweep.analysis), "rows": rows})
    return rows
