"""The reduced tube runs of the scene tests: one shared equilibration, then the cases two at a
time, then the angle table (pylib.studies.tube_table)."""
import json
import os
from concurrent.futures import ThreadPoolExecutor

from lmp_run import run_lmp
from pylib.studies import tube_table


def reduced_tube(out, base: dict, cases: list) -> dict:
    """inputs/tube.in with the variables ``base`` (the shared equilibrium first), then each
    case's extra variables; returns the table's JSON (static, runs) with its files' paths."""
    run_lmp("inputs/tube.in", dict(base, out=out, stop_after_equil="yes"), timeout=1200)

    def case(extra):
        run_lmp("inputs/tube.in", dict(base, out=out, **extra), timeout=1200)

    with ThreadPoolExecutor(2) as pool:
        list(pool.map(case, cases))
    files = tube_table.tube_table(str(out))
    assert os.path.getsize(files["plot"]) > 0
    data = json.load(open(files["json"]))
    data["files"] = files
    return data
