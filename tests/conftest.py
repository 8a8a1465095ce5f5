"""Shared set-up of the test rooms (unit/, styles/, scenes/ and the flat tests/ folder).

The helpers in tests/support/ are importable by their plain names from every test file:
``from lmp_run import run_lmp``, ``from config import ...``, ``import reference_model``,
``from synthetic import make_droplet_run``."""
import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SUPPORT = os.path.join(HERE, "support")
ROOT = os.path.dirname(HERE)
for path in (SUPPORT, ROOT):
    if path not in sys.path:
        sys.path.insert(0, path)


@pytest.fixture
def droplet_run(tmp_path):
    """A synthetic droplet run folder (meta.json + droplet.dump, gamma = 0.3 N/m)."""
    from synthetic import make_droplet_run
    return make_droplet_run(tmp_path)


# The suite runs on the machine's cores (scripts/test.sh: pytest-xdist, one test file per worker,
# so a file's module-scoped runs are made once, handed out in this order: --no-loadscope-reorder).
# The files whose set-up runs LAMMPS for minutes go first, longest first, so that the short files
# fill the other workers' time instead of one long file running alone at the end (set-up times
# of the last CI log, 2-core AMD EPYC).  Only the order changes; a file not listed keeps its
# place after them.
SLOW_FIRST = ("scenes/test_young.py", "scenes/test_clfriction_tube.py", "scenes/test_tube.py",
              "scenes/test_bridge_force.py", "scenes/test_capillary_rise.py", "scenes/test_rest_wall.py",
              "scenes/test_bridge.py", "scenes/test_oscillating_drop.py")


def pytest_collection_modifyitems(session, config, items):
    def rank(item):
        path = os.path.relpath(str(item.fspath), HERE).replace(os.sep, "/")
        return SLOW_FIRST.index(path) if path in SLOW_FIRST else len(SLOW_FIRST)
    items.sort(key=rank)      # stable: the order within a file and among the rest is kept
