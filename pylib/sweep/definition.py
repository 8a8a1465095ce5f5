"""Sweep definitions: cases of a deck from a JSON (or a dict), their variables and folders.

The format, the expansion of ``base``, ``cases`` and ``grid``, the placeholders and the
folder layout (``share_out_across``, ``result_dir``) are described in docs/sweeps.md;
the built-in definitions are ``pylib/sweep/definitions/<name>.json``.
"""
from __future__ import annotations

import argparse
import itertools
import json
import os
import re
import warnings
from dataclasses import dataclass, field
from typing import Callable

from ..measure import measurement

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILTIN_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "definitions")
DEFAULT_ROOT = os.path.join(ROOT, "runs", "sweeps")
DEFINITION_KEYS = {"name", "description", "deck", "base", "grid", "cases", "share_out_across",
                   "result_dir", "placeholders", "analysis", "analysis_params", "analysis_args", "analysis_dump",
                   "expected_minutes_2cores", "prepare"}


class SweepError(RuntimeError):
    """A sweep definition or its folders do not allow the requested operation."""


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
    """A named set of cases; ``analysis`` is a scene of :mod:`pylib.measure` (run with the
    keyword ``analysis_params``, on the case's ``analysis_dump`` if given, else the scene's own
    dump) or a callable ``run_dir -> dict`` of summary numbers, applied to each finished case
    folder."""
    name: str
    cases: list
    analysis: str | Callable | None = None
    analysis_params: dict = field(default_factory=dict)
    analysis_dump: str | None = None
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
                 analysis_params=analysis_params(definition), root=root,
                 analysis_dump=definition.get("analysis_dump"),
                 unset_placeholders=unset,
                 expected_minutes_2cores=definition.get("expected_minutes_2cores"),
                 description=definition.get("description", ""),
                 prepare=definition.get("prepare"))


def analysis_params(definition: dict) -> dict:
    """The keyword parameters of the definition's analysis: ``analysis_params``, and the
    deprecated command-line form ``analysis_args`` (e.g. ``["--t-start", "0.005"]``)
    converted, with a :class:`DeprecationWarning` that shows the new form."""
    scene = definition.get("analysis")
    params = dict(definition.get("analysis_params") or {})
    options = list(definition.get("analysis_args") or [])
    if not isinstance(scene, str):
        return params
    cls = measurement(scene)
    if options:
        old = options_to_params(cls, options)
        warnings.warn(f"sweep {definition.get('name')}: 'analysis_args' is deprecated; write "
                      f'"analysis_params": {json.dumps({**old, **params})}', DeprecationWarning, stacklevel=3)
        params = {**old, **params}
    unknown = sorted(set(params) - set(cls.parameters()))
    if unknown:
        raise SweepError(f"sweep {definition.get('name')}: analysis_params {unknown} are not "
                         f"parameters of {scene} (it has {', '.join(cls.parameters())})")
    return params


def options_to_params(cls, options: list) -> dict:
    """Command-line ``options`` of a measurement as the keyword parameters they set."""
    p = argparse.ArgumentParser(prog=f"python -m pylib {cls.scene}", add_help=False)
    cls.add_arguments(p)
    p.add_argument("--quiet", action="store_true")
    try:
        given, defaults = vars(p.parse_args(options)), vars(p.parse_args([]))
    except SystemExit:           # argparse printed why on stderr
        raise SweepError(f"analysis_args {options} are not options of 'python -m pylib {cls.scene}'") from None
    return {k: v for k, v in given.items() if k != "quiet" and v != defaults[k]}
