"""inputs/tube.in on two MPI ranks: the ranks sit side by side across the tube (pgrid x), so
each holds a mirror half of the liquid, walls and substrate; pgrid auto leaves LAMMPS's grid,
which cuts the tall box across (the liquid-rich bottom on one rank). The work per rank is
compared by the neighbour pairs of the two ranks (max / min), in both stages (the
equilibration builds the box, the moving stage reads the restart), at the thesis's spacing,
where the grid matters (measured: 1.06 side by side, 1.38 across; at L0 = 5e-5 m both ~1.1,
the reach being a large share of the half width)."""
import re

from lmp_run import run_lmp

TINY = {"L0": 2.5e-5, "tequil": 1e-4, "tdamp": 5e-5, "duration": 5e-5, "nframes": 2}


def grids_and_pair_shares(out: str):
    grids = re.findall(r"(\d+) by (\d+) by (\d+) MPI processor grid", out)
    neighs = re.findall(r"^Neighs:\s+\S+ ave\s+(\S+) max\s+(\S+) min", out, re.M)
    return [tuple(map(int, g)) for g in grids], [float(hi) / float(lo) for hi, lo in neighs]


def test_tube_two_ranks_grid(tmp_path):
    shares = {}
    for pgrid, grid in (("x", (2, 1, 1)), ("auto", (1, 2, 1))):
        out = run_lmp("inputs/tube.in", dict(TINY, out=str(tmp_path / pgrid), pgrid=pgrid), nprocs=2,
                      timeout=600)
        grids, shares[pgrid] = grids_and_pair_shares(out)
        assert len(grids) == 2 and all(g == grid for g in grids), (pgrid, grids)   # stages 1 and 2
        assert len(shares[pgrid]) >= 2, out[-2000:]
    # across the box the bottom rank holds the liquid and the substrate; side by side each
    # holds a mirror half (what remains is the half list's pairs across the cut, which LAMMPS
    # gives to the rank on the left when both atoms are in one row of bins)
    assert max(shares["x"]) < 1.1, shares
    assert max(shares["x"]) < min(shares["auto"]) - 0.1, shares
