"""Decks that say what they need (issue 13): the fragments in inputs/include/{setup,physics,build}/
open with '# needs: / defines: / types:', include nothing themselves (one level of include per
stage), and every include of a deck, an example, a test deck or a bench deck names a file that
exists.  No LAMMPS run."""
import glob
import os
import re

import pytest

from lmp_run import ROOT

FRAGMENTS = sorted(glob.glob(os.path.join(ROOT, "inputs", "include", "*", "*.lmp")))
INCLUDE = re.compile(r"""(?:^|["'\s])include\s+(inputs/include/\S+?\.lmp|tests/decks/\S+?\.lmp)""", re.M)


def rel(path):
    return os.path.relpath(path, ROOT)


def test_the_fragments_are_in_their_rooms():
    rooms = {os.path.basename(os.path.dirname(f)) for f in FRAGMENTS}
    assert rooms == {"setup", "physics", "build"}
    assert not glob.glob(os.path.join(ROOT, "inputs", "include", "*.lmp"))


@pytest.mark.parametrize("path", FRAGMENTS, ids=rel)
def test_a_fragment_says_what_it_needs_and_includes_nothing(path):
    lines = open(path).read().splitlines()
    header = []
    for line in lines:
        if not line.startswith("#"):
            break
        header.append(line)
    assert header and header[0].startswith("# needs:"), rel(path)
    assert any(l.startswith("# defines:") for l in header) and any(l.startswith("# types:") for l in header)
    commands = [l.split("#")[0] for l in lines]
    assert not any(re.search(r"(^|[\"\s])include\s", c) for c in commands), f"{rel(path)} includes another fragment"


def test_every_include_names_a_file_that_exists():
    decks = (glob.glob(os.path.join(ROOT, "inputs", "*.in")) + glob.glob(os.path.join(ROOT, "inputs", "examples", "*.in"))
             + glob.glob(os.path.join(ROOT, "tests", "decks", "*.lmp")) + glob.glob(os.path.join(ROOT, "bench", "*.lmp"))
             + glob.glob(os.path.join(ROOT, "tests", "*", "*.py")))
    missing = [(rel(d), p) for d in decks for p in INCLUDE.findall(open(d).read())
               if not os.path.exists(os.path.join(ROOT, p))]
    assert not missing
