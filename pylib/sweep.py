"""Sweeps: sets of LAMMPS cases run in parallel, restartably, with progress (thesis Ch. 5, 6).

A **case** is one deck run: the deck, its ``-var`` values and the *case folder* that holds
what the runner writes (``log.lammps``, ``stdout.txt``, ``DONE`` or ``FAILED``) and where
the analysis reads the run's dump and ``meta.json``. A **sweep** is a named list of cases,
with an optional analysis (a :mod:`pylib.cli` scene name) applied to every finished case.

Definition (code or JSON; built-ins in ``pylib/sweeps/<name>.json``)::

    {"name": "tube_etastar", "deck": "inputs/tube.in",
     "base":  {"travel": 1.2e-3},                       # every case
     "cases": [{"etastar": 0.003}, {"etastar": 0}],     # rows (optional)
     "grid":  {"U": [0.002, 0.02], "direction": ["advancing", "receding"]},
     "share_out_across": ["U", "direction", "etastar"], # optional, see below
     "result_dir": "{out}/{direction}_U{U}_eta{etastar}",
     "placeholders": {"AV_013": null},                   # optional, filled later
     "analysis": "tube", "analysis_args": ["--t-start", "0.001"],
     "expected_minutes_2cores": 600}

Expansion: every row of ``cases`` (one empty row if there is none) is crossed with the
cartesian product of ``grid``; each case is ``base`` updated by its row, then by its grid
point. A string value equal to a key of ``placeholders`` is replaced by that key's value;
keys still null make the sweep *unset* (listed by dry-run, refused by :func:`run_sweep`)
until the JSON is filled or ``--set KEY=value`` is given.

Folders (``root`` defaults to ``runs/sweeps/<name>/`` in the repository)::

    root/
      results.csv, results.json     collect(): one row per case
      <out>/                        the deck's ${out}
        <case folder>/              log.lammps, stdout.txt, DONE | FAILED, the run's dump,
                                    meta.json, analysis/ (the collected analysis' files)

The *slug* of a set of variables is its ``name-value`` pairs joined by ``_`` (characters
other than letters, digits, ``.``, ``+``, ``-`` become ``-``), taken over the variables
that vary between the sweep's cases (in definition order): stable and readable, e.g.
``N-8_vx-0.01``. Without ``share_out_across`` each case has its own ``out`` =
root/<slug of its varying variables>, which is also its case folder and its name. With
it, cases that differ only in the listed variables share one ``out`` (root/<slug of the
other varying variables>, or root itself if no other variable varies): the tube deck
keeps its equilibrium restart there and writes each run into a sub-folder, which
``result_dir`` names - a ``str.format`` template over the case's variables (as LAMMPS
sees them) and ``out``; that sub-folder is the case folder, and its path from the root the
case's name. For ``inputs/tube.in``::

    "share_out_across": ["U", "direction", "etastar"],
    "result_dir": "{out}/{direction}_U{U}_eta{etastar}"

Running (:func:`run_sweep`): ``mode="subprocess"`` runs ``lmp -in DECK -var ... -log
<case>/log.lammps`` (``mpirun -np K lmp ...`` with ``nprocs_per_case`` K > 1), cwd = the
repository root, ``jobs`` cases at a time, screen output in ``<case>/stdout.txt``;
``mode="mpi4py"`` runs under ``mpirun -np N python -m pylib sweep ... --mode mpi4py``, one
case at a time per rank, through the ``lammps`` module on ``MPI.COMM_SELF``. A case that
ends with exit status 0 and no ``ERROR`` line writes ``DONE`` (JSON: wall time, return
code, command, variables, start and end times); otherwise ``FAILED`` (the same, with the
ERROR line) and the other cases go on. A rerun skips the cases with a ``DONE`` (unless
``force``) and reruns the failed ones; a ``DONE`` written for other variables (apart from
``out``) is an error (:class:`SweepError`): use another root, or ``force``.

Serialisation rule - cases of one group (one ``out`` folder, i.e. one shared equilibrium
file) never equilibrate concurrently: *a case starts only if a case of its group has
already finished successfully (in this run or an earlier one), or no other case of its
group is running.* So the first case of each group runs alone within its group (groups
run side by side) and, once it is done, the rest of the group runs in parallel; if it
fails the next case of the group takes its place. The mpi4py mode applies the same rule in
two rounds: the first pending case of each group (round-robin over the ranks), a barrier,
then the rest (groups with a success round-robin case by case, groups still without one
kept whole on one rank).

Preparation - a definition may give ``"prepare": {"name": value, ...}``: variables that make
the deck write the group's shared state and stop (the tube and bridge decks:
``stop_after_equil yes``).  In the subprocess mode each group without a finished case then
first runs its preparation alone on all the cores (``mpirun -np jobs x nprocs``, in
``<group out>/prepare``, with its own ``DONE``), and its cases start together.

Progress: a tqdm bar over the cases and one status line per finished case (in the mpi4py
mode the status lines only, prefixed by the rank); the summary gives done / skipped /
failed and the total wall time.

Collection (:func:`collect`, also run by :func:`run_sweep`; no LAMMPS): for each case
with a ``DONE`` and a sweep ``analysis``, the measurement of :func:`pylib.cli.analyse` (with
``analysis_args``) on the case folder; its summary is cached in
``<case>/analysis/sweep_analysis.json`` (reused while newer than ``DONE``, same options).
One row per case - ``case``, ``status`` (DONE / FAILED / PENDING), ``wall_time``,
``error``, the variables, ``case_dir``, the flattened summary (a summary key equal to a
variable is left out when the values agree, else added as ``<scene>.<key>``;
``analysis_error`` if the measurement raised) - into ``root/results.csv`` and
``root/results.json``.
"""
from __future__ import annotations

import concurrent.futures as futures
import csv
import itertools
import json
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from typing import Callable

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILTIN_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sweeps")
DEFAULT_ROOT = os.path.join(ROOT, "runs", "sweeps")
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1"}
DONE, FAILED = "DONE", "FAILED"
STDOUT, LOG = "stdout.txt", "log.lammps"
DEFINITION_KEYS = {"name", "description", "deck", "base", "grid", "cases", "share_out_across",
                   "result_dir", "placeholders", "analysis", "analysis_args",
                   "expected_minutes_2cores", "prepare"}


class SweepError(RuntimeError):
    """A sweep definition or its folders do not allow the requested operation."""


# ---------------------------------------------------------------------------- definition
@dataclass
class Case:
    """One deck run: ``variables`` are its ``-var`` values (``out`` included, the deck's
    output folder); ``out`` is the case folder (logs, ``DONE``, the run's results)."""
    name: str
    deck: str
    variables: dict
    out: str

    @property
    def group(self) -> str:
        """Cases with the same deck ``out`` folder share what the deck writes there."""
        return os.path.normpath(str(self.variables.get("out", self.out)))

    def lammps_variables(self) -> dict:
        """The variables as the strings given to LAMMPS."""
        return {k: lammps_value(v) for k, v in self.variables.items()}

    def path(self, filename: str) -> str:
        """A file of the case folder."""
        return os.path.join(self.out, filename)


@dataclass
class Sweep:
    """A named set of cases; ``analysis`` is a :mod:`pylib.cli` scene name (or a callable
    ``run_dir -> dict`` of summary numbers) applied to each finished case folder."""
    name: str
    cases: list
    analysis: str | Callable | None = None
    analysis_args: tuple = ()
    root: str | None = None
    unset_placeholders: tuple = ()
    expected_minutes_2cores: float | None = None
    description: str = ""
    prepare: dict | None = None

    def __post_init__(self):
        self.root = os.path.abspath(self.root or os.path.join(DEFAULT_ROOT, self.name))
        check_distinct(self.cases)

    @property
    def groups(self) -> dict:
        """group -> its cases, in definition order."""
        out = {}
        for case in self.cases:
            out.setdefault(case.group, []).append(case)
        return out


def lammps_value(value) -> str:
    """A variable value as LAMMPS gets it on the command line (and as folder names show
    it): numbers as Python prints them (0.0002, 2e-05), booleans as yes/no."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    return repr(value) if isinstance(value, float) else str(value)


def slug(variables: dict) -> str:
    """A stable, filesystem-safe folder name for ``variables``: ``U-0.002_direction-advancing``."""
    pairs = (f"{k}-{lammps_value(v)}" for k, v in variables.items())
    return re.sub(r"[^A-Za-z0-9.+\-_]", "-", "_".join(pairs)) or "case"


def grid_points(grid: dict) -> list:
    """The cartesian product of ``grid`` (name -> values) as a list of dicts."""
    names = list(grid)
    for name in names:
        if not isinstance(grid[name], (list, tuple)) or not grid[name]:
            raise SweepError(f"grid {name!r}: give a non-empty list of values, got {grid[name]!r}")
    return [dict(zip(names, values)) for values in itertools.product(*(grid[n] for n in names))]


def expand_variables(base: dict, rows=None, grid=None) -> list:
    """Every row crossed with every grid point, each over ``base``: a list of dicts."""
    rows = list(rows) if rows else [{}]
    points = grid_points(grid) if grid else [{}]
    return [{**base, **row, **point} for row in rows for point in points]


def varying_names(variable_sets: list) -> list:
    """The names whose value differs between the sets (first-seen order)."""
    names = list(dict.fromkeys(k for vs in variable_sets for k in vs))
    return [n for n in names if len({lammps_value(vs.get(n, "")) for vs in variable_sets}) > 1]


def fill_placeholders(variable_sets: list, placeholders: dict) -> tuple:
    """Replace placeholder names by their values; returns the names still unset."""
    unset = set()
    for vs in variable_sets:
        for k, v in vs.items():
            if isinstance(v, str) and v in placeholders:
                if placeholders[v] is None:
                    unset.add(v)
                else:
                    vs[k] = placeholders[v]
    return tuple(sorted(unset))


def make_cases(deck: str, variable_sets: list, root: str, share_out_across=None,
               result_dir: str | None = None) -> list:
    """Cases of ``deck`` for each set of variables, with folders under ``root`` (module doc)."""
    varying = varying_names(variable_sets)
    shared = list(share_out_across or [])
    cases = []
    for vs in variable_sets:
        name = slug({k: vs[k] for k in varying if k in vs})
        if shared:
            static = {k: vs[k] for k in varying if k in vs and k not in shared}
            out = os.path.join(root, slug(static)) if static else root
        else:
            out = os.path.join(root, name)
        variables = {**vs, "out": out}
        case_dir = os.path.normpath(format_result_dir(result_dir, variables) if result_dir else out)
        if result_dir and is_inside(case_dir, root):
            name = os.path.relpath(case_dir, root)      # the name is where to look
        cases.append(Case(name, deck, variables, case_dir))
    return cases


def is_inside(path: str, folder: str) -> bool:
    """True if ``path`` lies below ``folder``."""
    path, folder = os.path.abspath(path), os.path.abspath(folder)
    return path != folder and os.path.commonpath([path, folder]) == folder


def format_result_dir(template: str, variables: dict) -> str:
    """``template`` formatted with the case's variables as LAMMPS sees them."""
    try:
        return template.format(**{k: lammps_value(v) for k, v in variables.items()})
    except KeyError as exc:
        raise SweepError(f"result_dir {template!r} needs variable {exc.args[0]!r}; "
                         f"give it in 'base'") from None


def check_distinct(cases: list) -> None:
    """Distinct case names and case folders, else :class:`SweepError`."""
    for attr in ("name", "out"):
        seen = {}
        for case in cases:
            key = getattr(case, attr)
            if key in seen:
                raise SweepError(f"cases {seen[key].variables} and {case.variables} share the "
                                 f"case {attr} {key!r}; with share_out_across, result_dir must "
                                 "contain every variable listed there")
            seen[key] = case


def sweep_from_dict(definition: dict, root: str | None = None, overrides: dict | None = None) -> Sweep:
    """A :class:`Sweep` from a definition dict (the JSON format of the module doc).

    ``overrides`` (``--set``) fill placeholders of that name, else update ``base``; setting
    a variable the definition varies is an error."""
    unknown = {k for k in definition if k not in DEFINITION_KEYS and not k.endswith("note")}
    if unknown:
        raise SweepError(f"sweep definition: unknown key(s) {sorted(unknown)}; known: "
                         f"{sorted(DEFINITION_KEYS)} and comments '*note'")
    for key in ("name", "deck"):
        if key not in definition:
            raise SweepError(f"sweep definition lacks {key!r}")
    placeholders = dict(definition.get("placeholders") or {})
    base = dict(definition.get("base") or {})
    varied = {k for row in definition.get("cases") or [] for k in row} | set(definition.get("grid") or {})
    for k, v in (overrides or {}).items():
        if k in placeholders:
            placeholders[k] = v
        elif k in varied:
            raise SweepError(f"--set {k}: the sweep varies {k!r}; edit the definition instead")
        else:
            base[k] = v
    variable_sets = expand_variables(base, definition.get("cases"), definition.get("grid"))
    unset = fill_placeholders(variable_sets, placeholders)
    name = definition["name"]
    root = os.path.abspath(root or os.path.join(DEFAULT_ROOT, name))
    cases = make_cases(definition["deck"], variable_sets, root, definition.get("share_out_across"),
                       definition.get("result_dir"))
    return Sweep(name, cases, analysis=definition.get("analysis"),
                 analysis_args=tuple(definition.get("analysis_args") or ()), root=root,
                 unset_placeholders=unset,
                 expected_minutes_2cores=definition.get("expected_minutes_2cores"),
                 description=definition.get("description", ""),
                 prepare=definition.get("prepare"))


def builtin_sweeps() -> list:
    """Names of the definitions in ``pylib/sweeps/``."""
    if not os.path.isdir(BUILTIN_DIR):
        return []
    return sorted(f[:-5] for f in os.listdir(BUILTIN_DIR) if f.endswith(".json"))


def definition_path(name_or_path: str) -> str:
    """The JSON file of a path or of a built-in sweep name."""
    if os.path.isfile(name_or_path):
        return name_or_path
    path = os.path.join(BUILTIN_DIR, f"{name_or_path}.json")
    if os.path.isfile(path):
        return path
    raise SweepError(f"{name_or_path!r}: neither a file nor a built-in sweep "
                     f"({', '.join(builtin_sweeps())})")


def load_sweep(name_or_path: str, root: str | None = None, overrides: dict | None = None) -> Sweep:
    """A sweep from a JSON file or a built-in name (see :func:`sweep_from_dict`)."""
    path = definition_path(name_or_path)
    with open(path) as fh:
        try:
            definition = json.load(fh)
        except json.JSONDecodeError as exc:
            raise SweepError(f"{path}: not valid JSON: {exc}") from None
    return sweep_from_dict(definition, root, overrides)


def parse_assignment(text: str) -> tuple:
    """``'U=0.02'`` -> ``('U', 0.02)``; values are JSON when they parse, else strings."""
    if "=" not in text:
        raise SweepError(f"--set {text!r}: write NAME=VALUE")
    name, value = text.split("=", 1)
    try:
        return name.strip(), json.loads(value)
    except json.JSONDecodeError:
        return name.strip(), value


# ---------------------------------------------------------------------------- status files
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


# ---------------------------------------------------------------------------- commands
def lmp_command(case: Case, nprocs: int = 1, lmp: str = "lmp") -> list:
    """The command line of a case: ``[mpirun -np K] [stdbuf -oL] lmp -in DECK -log ... -var ...``.

    ``stdbuf -oL`` (when present) keeps the ERROR line LAMMPS prints before aborting."""
    cmd = ["stdbuf", "-oL"] if shutil.which("stdbuf") else []
    cmd += [lmp, "-in", case.deck, "-log", case.path(LOG)]
    for k, v in case.lammps_variables().items():
        cmd += ["-var", k, v]
    return (["mpirun", "-np", str(nprocs)] if nprocs > 1 else []) + cmd


def library_args(case: Case) -> list:
    """The ``cmdargs`` of the ``lammps`` module for a case (screen into ``stdout.txt``)."""
    args = ["-log", case.path(LOG), "-screen", case.path(STDOUT)]
    for k, v in case.lammps_variables().items():
        args += ["-var", k, v]
    return args


def first_error(text: str) -> str | None:
    """The first ``ERROR`` line of a LAMMPS output (``ERROR on proc N:`` shortened)."""
    for line in text.splitlines():
        if line.startswith("ERROR"):
            return re.sub(r"^ERROR on proc \d+:", "ERROR:", line.strip())
    return None


def failure_message(text: str, returncode: int) -> str | None:
    """Why a run failed (its ERROR line, or the exit status and last line), None if it did not."""
    error = first_error(text)
    if error:
        return error
    if returncode != 0:
        last = next((l.strip() for l in reversed(text.splitlines()) if l.strip()), "")
        return f"exit status {returncode}" + (f"; last line: {last}" if last else "")
    return None


# ---------------------------------------------------------------------------- running
@dataclass
class CaseResult:
    """What became of a case in one :func:`run_sweep`: status 'done', 'skipped' or 'failed'."""
    case: Case
    status: str
    wall_time: float = 0.0
    returncode: int | None = None
    error: str | None = None
    attempts: int = 0

    def line(self) -> str:
        """A one-line status."""
        text = f"{self.status.upper() if self.status == 'failed' else self.status:8s} {self.case.name}"
        if self.status != "skipped":
            text += f"  ({format_duration(self.wall_time)})"
        return text + (f"  {self.error}" if self.error else "")


@dataclass
class SweepSummary:
    """The results of :func:`run_sweep`, one per case, and the total wall time."""
    name: str
    results: list = field(default_factory=list)
    wall_time: float = 0.0

    def of_status(self, status: str) -> list:
        """The results of one status ('done', 'skipped', 'failed')."""
        return [r for r in self.results if r.status == status]

    @property
    def done(self):
        return self.of_status("done")

    @property
    def skipped(self):
        return self.of_status("skipped")

    @property
    def failed(self):
        return self.of_status("failed")

    def line(self) -> str:
        return (f"sweep {self.name}: {len(self.results)} cases: {len(self.done)} done, "
                f"{len(self.skipped)} skipped, {len(self.failed)} failed in "
                f"{format_duration(self.wall_time)}")


def format_duration(seconds: float) -> str:
    """``12.3 s``, or ``h:mm:ss`` from one minute on."""
    if seconds < 60:
        return f"{seconds:.1f} s"
    s = int(round(seconds))
    return f"{s // 3600}:{s % 3600 // 60:02d}:{s % 60:02d}"


def _record(case: Case, status: str, started: float, returncode, error, attempts, command) -> dict:
    finished = time.time()
    return {"status": status, "returncode": returncode, "error": error,
            "wall_time": finished - started, "started": started, "finished": finished,
            "attempts": attempts, "deck": case.deck, "command": command,
            "variables": case.lammps_variables()}


def _finish(case: Case, record: dict) -> CaseResult:
    write_status(case, record)
    return CaseResult(case, record["status"], record["wall_time"], record["returncode"],
                      record["error"], record["attempts"])


def run_case_subprocess(case: Case, nprocs: int = 1, retries: int = 0, cwd: str = ROOT,
                        lmp: str = "lmp", timeout: float | None = None) -> CaseResult:
    """Run one case as an ``lmp`` process (``mpirun -np nprocs`` if > 1), up to
    ``1 + retries`` times; write its ``DONE`` or ``FAILED``."""
    command = lmp_command(case, nprocs, lmp)
    env = {**MPI_ENV, **os.environ}
    started = time.time()
    for attempt in range(1, retries + 2):
        os.makedirs(case.out, exist_ok=True)
        with open(case.path(STDOUT), "w") as fh:
            try:
                returncode = subprocess.run(command, cwd=cwd, stdout=fh, stderr=subprocess.STDOUT,
                                            env=env, timeout=timeout).returncode
            except subprocess.TimeoutExpired:
                returncode = -1
                fh.write(f"\nERROR: sweep runner: no end within the timeout of {timeout} s\n")
            except FileNotFoundError as exc:
                returncode = 127
                fh.write(f"ERROR: sweep runner: cannot start {command[0]}: {exc}\n")
        with open(case.path(STDOUT)) as fh:
            error = failure_message(fh.read(), returncode)
        if error is None:
            break
    status = "failed" if error else "done"
    return _finish(case, _record(case, status, started, returncode, error, attempt, command))


def run_case_library(case: Case, retries: int = 0, cwd: str = ROOT) -> CaseResult:
    """Run one case in this process through the ``lammps`` module on ``MPI.COMM_SELF``."""
    from lammps import lammps
    from mpi4py import MPI

    started = time.time()
    here = os.getcwd()
    for attempt in range(1, retries + 2):
        os.makedirs(case.out, exist_ok=True)
        os.chdir(cwd)
        error = None
        try:
            lmp = lammps(comm=MPI.COMM_SELF, cmdargs=library_args(case))
            try:
                lmp.file(case.deck)
            finally:
                lmp.close()
        except Exception as exc:  # the lammps module raises a plain Exception
            error = str(exc) or type(exc).__name__
        finally:
            os.chdir(here)
        if os.path.exists(case.path(STDOUT)):
            with open(case.path(STDOUT)) as fh:
                error = first_error(fh.read()) or error
        if error is None:
            break
    status = "failed" if error else "done"
    returncode = 1 if error else 0
    return _finish(case, _record(case, status, started, returncode, error, attempt,
                                 ["lammps", "-in", case.deck] + library_args(case)))


def plan(sweep: Sweep, force: bool = False) -> tuple:
    """``(to_run, skipped)``: the cases to run and those with a valid ``DONE``."""
    if sweep.unset_placeholders:
        raise SweepError(f"sweep {sweep.name}: placeholder(s) {', '.join(sweep.unset_placeholders)} "
                         "not set; fill them in the definition or give --set NAME=value")
    missing = sorted({c.deck for c in sweep.cases if not os.path.isfile(os.path.join(ROOT, c.deck))})
    if missing:
        raise SweepError(f"sweep {sweep.name}: no deck {', '.join(missing)} (paths are relative "
                         f"to the repository root {ROOT})")
    if force:
        return list(sweep.cases), []
    skipped = [c for c in sweep.cases if is_done(c)]
    return [c for c in sweep.cases if c not in skipped], skipped


def may_start(case: Case, running: list, finished_groups: set) -> bool:
    """The serialisation rule: a case of a group with a finished case, or of a group none of
    whose cases is running."""
    return case.group in finished_groups or all(r.group != case.group for r in running)


def run_pool(cases: list, launch: Callable, jobs: int, finished_groups: set):
    """Run ``launch(case)`` for ``cases``, ``jobs`` at a time, under :func:`may_start`;
    yields each :class:`CaseResult` as it finishes."""
    waiting = list(cases)
    with futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        running = {}
        while waiting or running:
            for case in list(waiting):
                if len(running) < jobs and may_start(case, list(running.values()), finished_groups):
                    waiting.remove(case)
                    running[pool.submit(launch, case)] = case
            finished, _ = futures.wait(running, return_when=futures.FIRST_COMPLETED)
            for fut in finished:
                result = fut.result()
                del running[fut]
                if result.status == "done":
                    finished_groups.add(result.case.group)
                yield result


def _progress(total: int, initial: int, quiet: bool, name: str):
    """A tqdm bar over the cases (the skipped ones counted from the start)."""
    from tqdm import tqdm
    return tqdm(total=total, initial=initial, desc=name, unit="case", disable=quiet,
                dynamic_ncols=True)


def _report(bar, result: CaseResult, quiet: bool):
    """The status line of a finished case above the bar, and one step of the bar."""
    if not quiet:
        bar.write(result.line())
    bar.update(1)


def prepare_case(sweep: Sweep, group_cases: list) -> Case:
    """The preparation run of a group: its first case's variables plus the definition's
    ``prepare`` ones (e.g. ``stop_after_equil yes``: the deck writes the group's shared
    equilibrium and stops), in ``<group out>/prepare``."""
    first = group_cases[0]
    rel = os.path.relpath(first.group, sweep.root)
    return Case("prepare" if rel == "." else f"{rel}/prepare", first.deck,
                {**first.variables, **sweep.prepare}, os.path.join(first.group, "prepare"))


def prepare_groups(sweep: Sweep, to_run: list, finished_groups: set, nprocs: int, lmp: str,
                   timeout, quiet: bool) -> set:
    """With a ``prepare`` entry: before the cases, each group that has no finished case runs
    its preparation alone on all the cores (``mpirun -np jobs x nprocs``), so that its cases
    then start together instead of waiting for a first one.  Returns the groups prepared
    (a failed preparation is reported and its group falls back to the first-case rule)."""
    if not sweep.prepare:
        return set()
    done = set()
    for group, cases in sweep.groups.items():
        if group in finished_groups or not any(c.group == group for c in to_run):
            continue
        case = prepare_case(sweep, cases)
        if is_done(case):
            done.add(group)
            continue
        if not quiet:
            print(f"preparing {case.name} on {nprocs} process(es) ...", flush=True)
        result = run_case_subprocess(case, nprocs, 0, lmp=lmp, timeout=timeout)
        if not quiet:
            print(result.line(), flush=True)
        if result.status == "done":
            done.add(group)
    return done


def run_subprocess_mode(sweep: Sweep, to_run: list, skipped: list, jobs: int, nprocs: int,
                        retries: int, quiet: bool, lmp: str, timeout) -> list:
    """All of ``to_run`` as ``lmp`` processes; the results (skipped ones first)."""
    results = [CaseResult(c, "skipped") for c in skipped]
    finished_groups = {c.group for c in skipped}
    finished_groups |= prepare_groups(sweep, to_run, finished_groups, jobs * nprocs, lmp, timeout, quiet)

    def launch(case):
        return run_case_subprocess(case, nprocs, retries, lmp=lmp, timeout=timeout)

    with _progress(len(sweep.cases), len(skipped), quiet, sweep.name) as bar:
        for result in run_pool(to_run, launch, jobs, finished_groups):
            results.append(result)
            _report(bar, result, quiet)
    return results


def mpi_rounds(to_run: list, finished_groups: set, size: int) -> tuple:
    """The first round (one pending case of each group without a finished case) and a
    function giving, after it, each rank's share of the rest."""
    leaders = []
    for case in to_run:
        if case.group not in finished_groups and all(l.group != case.group for l in leaders):
            leaders.append(case)
    rest = [c for c in to_run if c not in leaders]

    def second_round(groups_done: set) -> list:
        shares = [[] for _ in range(size)]
        free = [c for c in rest if c.group in groups_done]
        for k, case in enumerate(free):
            shares[k % size].append(case)
        serial = {}
        for case in rest:
            if case.group not in groups_done:
                serial.setdefault(case.group, []).append(case)
        for k, group_cases in enumerate(serial.values()):
            shares[(len(free) + k) % size].extend(group_cases)
        return shares

    return leaders, second_round


def run_mpi4py_mode(sweep: Sweep, to_run: list, skipped: list, retries: int, quiet: bool) -> list:
    """All of ``to_run`` over the ranks of ``MPI.COMM_WORLD``; every rank gets all results."""
    from mpi4py import MPI

    comm = MPI.COMM_WORLD
    rank, size = comm.Get_rank(), comm.Get_size()
    finished_groups = {c.group for c in skipped}
    leaders, second_round = mpi_rounds(to_run, finished_groups, size)

    def run_share(cases):
        mine = []
        for case in cases:
            result = run_case_library(case, retries)
            if not quiet:
                print(f"[rank {rank}] {result.line()}", flush=True)
            mine.append(result)
        return [r for share in comm.allgather(mine) for r in share]

    first = run_share(leaders[rank::size])
    finished_groups |= {r.case.group for r in first if r.status == "done"}
    second = run_share(second_round(finished_groups)[rank])
    return [CaseResult(c, "skipped") for c in skipped] + first + second


def default_jobs(nprocs_per_case: int = 1) -> int:
    """Cases at a time so that jobs x processes per case fills the cores."""
    return max(1, (os.cpu_count() or 1) // max(1, nprocs_per_case))


def run_sweep(sweep: Sweep, jobs: int | None = None, nprocs_per_case: int = 1,
              mode: str = "subprocess", retries: int = 0, force: bool = False,
              quiet: bool = False, collect_results: bool = True, lmp: str = "lmp",
              timeout: float | None = None) -> SweepSummary:
    """Run the cases of ``sweep`` that have no ``DONE`` (all with ``force``) and collect.

    ``jobs`` cases at a time (default: cores / nprocs_per_case) in ``mode`` 'subprocess';
    in 'mpi4py' one per rank of ``MPI.COMM_WORLD`` (``jobs`` and ``nprocs_per_case`` do not
    apply). Failed cases are retried ``retries`` times. With ``collect_results``,
    :func:`collect` writes ``results.csv``/``results.json`` (rank 0 only in mpi4py mode)."""
    if mode not in ("subprocess", "mpi4py"):
        raise SweepError(f"mode {mode!r}: use 'subprocess' or 'mpi4py'")
    started = time.time()
    to_run, skipped = plan(sweep, force)
    rank = 0
    if mode == "mpi4py":
        from mpi4py import MPI
        rank = MPI.COMM_WORLD.Get_rank()
        MPI.COMM_WORLD.Barrier()      # every rank has read the DONE files before any is written
        results = run_mpi4py_mode(sweep, to_run, skipped, retries, quiet)
    else:
        results = run_subprocess_mode(sweep, to_run, skipped, jobs or default_jobs(nprocs_per_case),
                                      nprocs_per_case, retries, quiet, lmp, timeout)
    order = {c.name: k for k, c in enumerate(sweep.cases)}     # names are unique
    results.sort(key=lambda r: order[r.case.name])
    summary = SweepSummary(sweep.name, results, time.time() - started)
    if collect_results and rank == 0:
        collect(sweep, quiet=quiet)
    return summary


def dry_run(sweep: Sweep, nprocs_per_case: int = 1, mode: str = "subprocess", lmp: str = "lmp") -> list:
    """One line per case: its state (done/failed/pending, 'first' for a group's first
    case) and its command line; no LAMMPS is started."""
    lines = [f"sweep {sweep.name}: {len(sweep.cases)} cases in {len(sweep.groups)} group(s), "
             f"root {sweep.root}"]
    if sweep.unset_placeholders:
        lines.append(f"placeholders not set: {', '.join(sweep.unset_placeholders)} (use --set NAME=value)")
    firsts = {id(cases[0]) for cases in sweep.groups.values() if len(cases) > 1}
    for case in sweep.cases:
        record = read_status(case)
        state = record["status"] if record else "pending"
        mark = " first" if id(case) in firsts else ""
        cmd = lmp_command(case, nprocs_per_case, lmp) if mode == "subprocess" else \
            ["lammps", "-in", case.deck] + library_args(case)
        lines.append(f"[{state}{mark}] {case.name}: {' '.join(cmd)}")
    return lines


# ---------------------------------------------------------------------------- collection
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


def analyse_case(case: Case, analysis, options=(), reanalyse: bool = False) -> dict:
    """The analysis summary of a finished case folder (:func:`pylib.cli.analyse` for a scene
    name, or ``analysis(run_dir)`` for a callable). A scene's summary is kept in
    ``<case>/analysis/sweep_analysis.json`` and reused while it is newer than ``DONE`` and
    was made with the same options."""
    if callable(analysis):
        return dict(analysis(case.out))
    from . import cli
    from .analysis import write_json

    cache = analysis_cache_path(case)
    key = {"scene": analysis, "options": list(options)}
    if not reanalyse and os.path.exists(cache) and \
            os.path.getmtime(cache) >= os.path.getmtime(case.path(DONE)):
        with open(cache) as fh:
            cached = json.load(fh)
        if cached.get("key") == key:
            return cached["summary"]
    try:
        result, _ = cli.analyse(analysis, case.out, list(options) + ["--quiet"])
    except SystemExit:           # argparse rejected the options (its message is on stderr)
        raise SweepError(f"analysis_args {list(options)} are not options of "
                         f"'python -m pylib {analysis}'") from None
    summary = result.results.summary
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    write_json(cache, {"key": key, "summary": summary})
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
            summary = flatten(analyse_case(case, sweep.analysis, sweep.analysis_args, reanalyse))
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
    from .analysis import write_json

    rows = [case_row(sweep, case, reanalyse)
            for case in tqdm(sweep.cases, desc=f"collect {sweep.name}", unit="case", disable=quiet)]
    os.makedirs(sweep.root, exist_ok=True)
    write_table(os.path.join(sweep.root, "results.csv"), rows)
    write_json(os.path.join(sweep.root, "results.json"),
               {"sweep": sweep.name, "analysis": analysis_label(sweep.analysis), "rows": rows})
    return rows


# ---------------------------------------------------------------------------- CLI
def add_arguments(p) -> None:
    """The options of ``python -m pylib sweep``."""
    p.add_argument("definition", nargs="?", metavar="DEFINITION",
                   help=f"a sweep JSON file or a built-in name ({', '.join(builtin_sweeps())})")
    p.add_argument("--list", action="store_true", help="list the built-in sweeps and exit")
    p.add_argument("--jobs", type=int, help="cases at a time (default: cores / --nprocs)")
    p.add_argument("--nprocs", type=int, default=1, help="MPI processes per case (mpirun -np K lmp)")
    p.add_argument("--mode", choices=("subprocess", "mpi4py"), default="subprocess",
                   help="subprocess: lmp processes; mpi4py: under mpirun -np N, one case per rank")
    p.add_argument("--retries", type=int, default=0, help="reruns of a failing case")
    p.add_argument("--force", action="store_true", help="rerun cases that have a DONE")
    p.add_argument("--dry-run", action="store_true", help="list the cases and command lines only")
    p.add_argument("--collect-only", action="store_true", help="only rebuild results.csv/json")
    p.add_argument("--reanalyse", action="store_true", help="redo the analyses when collecting")
    p.add_argument("--root", help="sweep root folder (default runs/sweeps/<name>)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="set a variable of every case (or fill a placeholder); repeatable")
    p.add_argument("--quiet", action="store_true", help="no progress bar and status lines")


def is_rank_zero(mode: str) -> bool:
    """False on the ranks > 0 of the mpi4py mode."""
    if mode != "mpi4py":
        return True
    from mpi4py import MPI
    return MPI.COMM_WORLD.Get_rank() == 0


def main(args) -> int:
    """``python -m pylib sweep``: run, dry-run or collect a sweep; 1 if a case failed."""
    if args.list or not args.definition:
        for name in builtin_sweeps():
            print(name)
        if not args.list:
            print("give a DEFINITION: a JSON file or one of the names above", file=sys.stderr)
        return 0 if args.list else 2
    overrides = dict(parse_assignment(s) for s in args.set)
    sweep = load_sweep(args.definition, args.root, overrides)
    if args.dry_run:
        print("\n".join(dry_run(sweep, args.nprocs, args.mode)))
        return 0
    if args.collect_only:
        rows = collect(sweep, reanalyse=args.reanalyse, quiet=args.quiet)
        print(f"collected {len(rows)} cases into {os.path.join(sweep.root, 'results.csv')}")
        return 0
    summary = run_sweep(sweep, jobs=args.jobs, nprocs_per_case=args.nprocs, mode=args.mode,
                        retries=args.retries, force=args.force, quiet=args.quiet)
    if is_rank_zero(args.mode):
        print(summary.line())
        print(f"results: {os.path.join(sweep.root, 'results.csv')}")
        sys.stdout.flush()
    return 1 if summary.failed else 0
