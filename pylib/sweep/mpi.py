"""The mpi4py mode: under ``mpirun -np N python -m pylib sweep ... --mode mpi4py`` every rank
runs its share of the cases through the ``lammps`` module, in two rounds (the first case
of each group without a finished one, a barrier, then the rest) so that a group's shared
equilibrium is written once.
"""
from __future__ import annotations

from .launch import CaseResult, run_case_library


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


def is_rank_zero(mode: str) -> bool:
    """False on the ranks > 0 of the mpi4py mode."""
    if mode != "mpi4py":
        return True
    from mpi4py import MPI
    return MPI.COMM_WORLD.Get_rank() == 0
