"""The state of a case on disk: its ``DONE`` or ``FAILED`` record (JSON) in the case folder.

A case is done when its ``DONE`` was written for the same variables (``out`` apart); a
``DONE`` for other variables is an error, so that a sweep never mixes old and new results.
"""
from __future__ import annotations

import json
import os

from .definition import Case, SweepError, lammps_value

DONE, FAILED = "DONE", "FAILED"
STDOUT, LOG = "stdout.txt", "log.lammps"


def read_status(case: Case) -> dict | None:
    """The case's ``DONE`` (status 'done') or ``FAILED`` (status 'failed') record, or None."""
    for filename in (DONE, FAILED):
        path = case.path(filename)
        if os.path.exists(path):
            with open(path) as fh:
                try:
                    return json.load(fh)
                except json.JSONDecodeError:
                    return {"status": filename.lower(), "error": f"{path}: unreadable"}
    return None


def write_status(case: Case, record: dict) -> str:
    """Write ``record`` as the case's ``DONE`` or ``FAILED`` (by ``record['status']``) and
    remove the other one."""
    done = record["status"] == "done"
    keep, drop = (DONE, FAILED) if done else (FAILED, DONE)
    os.makedirs(case.out, exist_ok=True)
    if os.path.exists(case.path(drop)):
        os.remove(case.path(drop))
    with open(case.path(keep), "w") as fh:
        json.dump(record, fh, indent=1)
    return case.path(keep)


def comparable_variables(variables: dict) -> dict:
    """The variables a ``DONE`` must match to be reused (``out`` left out: the folder is the key)."""
    return {k: lammps_value(v) for k, v in variables.items() if k != "out"}


def is_done(case: Case) -> bool:
    """True if the case has a ``DONE`` for its variables; :class:`SweepError` for a ``DONE``
    written with other variables."""
    record = read_status(case)
    if not record or record.get("status") != "done":
        return False
    recorded = comparable_variables(record.get("variables", {}))
    current = comparable_variables(case.variables)
    if recorded != current:
        changed = {k: (recorded.get(k), current.get(k)) for k in set(recorded) | set(current)
                   if recorded.get(k) != current.get(k)}
        raise SweepError(f"{case.path(DONE)} was written for other variables "
                         f"({', '.join(f'{k}: {a} -> {b}' for k, (a, b) in sorted(changed.items()))}); "
                         "use another --root, or --force to rerun")
    return True
