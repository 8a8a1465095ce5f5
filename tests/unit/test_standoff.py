"""pylib.studies.standoff: the standoffs of synthetic first layers of known height, on a plate
and in a tube (its two walls and its substrate), at any spacing."""
import numpy as np
import pytest

from pylib.io.dump import Frame
from pylib.studies import standoff


def frame(types, xy):
    n = len(types)
    x = np.column_stack([np.asarray(xy, float), np.zeros(n)])
    return Frame(0, 0.0, np.arange(1, n + 1), np.asarray(types), x, np.zeros((n, 3)), {})


@pytest.mark.parametrize("L0", [2.5e-5, 5e-5, 1e-4])
def test_a_plate_s_layers_are_counted_by_their_height(L0):
    rng = np.random.default_rng(1)
    heights = np.r_[rng.uniform(0.2, 0.75, 7), rng.uniform(0.85, 1.75, 30), rng.uniform(1.9, 9, 50)]
    xs = rng.uniform(-20, 20, heights.size)
    fr = frame([1] * heights.size + [2], np.r_[np.column_stack([xs, heights]), [[0, -0.5]]] * L0)
    meta = {"L0": L0, "scene": "sessile", "plate_top": 0.0, "liquid_types": [1]}
    assert standoff.layer_counts(fr, meta) == (7, 30)
    assert np.allclose(np.sort(standoff.standoffs(fr, meta)), np.sort(heights))


@pytest.mark.parametrize("L0", [2.5e-5, 5e-5])
def test_a_tube_s_walls_and_substrate_all_count(L0):
    W = 24 * L0
    liquid = [[0.35, 10], [1.3, 12], [23.7, 15], [22.6, 14], [12, 1.0 + 0.3], [12, 1.0 + 1.5], [12, 8]]
    # the substrate's top row at y = 0.5 L0: its surface at y = 1 L0
    solids = [[x, 0.5] for x in range(0, 24)]
    types = [1] * len(liquid) + [3] * len(solids)
    fr = frame(types, np.array(liquid + solids, float) * L0)
    meta = {"L0": L0, "scene": "tube", "x_wall_left": 0.0, "x_wall_right": W, "substrate_type": 3}
    d = standoff.standoffs(fr, meta)
    assert np.allclose(d, [0.35, 1.3, 0.3, 1.4, 0.3, 1.5, 7.0])
    assert standoff.layer_counts(fr, meta) == (3, 3)


def test_another_scene_is_refused():
    fr = frame([1], [[0.0, 0.0]])
    with pytest.raises(ValueError, match="scene 'bridge'"):
        standoff.standoffs(fr, {"L0": 5e-5, "scene": "bridge"})
