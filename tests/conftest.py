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
