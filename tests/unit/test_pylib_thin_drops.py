"""The sessile contact angle on thin drops (issue 14, item 7), on synthetic 2D caps of known
angle: 20-150 deg, 40-200 particles across the base, three spacings, jitter 0-0.2 L0 and
several seeds (tests/support/synthetic.py: rows stacked on the plate as SPH layers are, a
random horizontal lattice phase).

- The area/base estimate (A = R^2 (theta - sin theta cos theta), a = R sin theta) is within
  2 deg everywhere.
- The circle fit above the three skipped layers is within 2 deg, with each half-drop angle
  within 2.5 deg, or refused (NaN, with the reason) when the surface rises less than 8
  spacings above those layers; a drop that tall is never refused.
- The issue's example (30 deg, 2.5e-5 m spacing, 1 mm base, jitter 0.15 L0; 23.1 deg
  before) is refused by the circle with a message giving the area estimate, which is right.
"""
import math

import numpy as np
import pytest

from pylib import cli, io, report
from pylib.measure import sessile
from synthetic import make_sessile_run, sessile_cap

SPACINGS = (2.5e-5, 1.0e-5, 5.0e-5)
ANGLES = (20, 25, 30, 40, 60, 90, 120, 150)
SIZES = (40, 80, 200)


def measure(theta, n, jitter, seed, spacing):
    liquid, _ = sessile_cap(theta, n, spacing, jitter, seed)
    return sessile.sessile_angles(liquid, spacing ** 2, 0.0, spacing, skip_layers=3)


@pytest.mark.parametrize("theta", ANGLES)
def test_thin_and_thick_caps_within_2_degrees_or_refused(theta):
    rows = []
    for n in SIZES:
        for k, (jitter, seed) in enumerate(((0.0, 1), (0.1, 2), (0.15, 3), (0.2, 4))):
            spacing = SPACINGS[k % 3]
            a = measure(theta, n, jitter, seed, spacing)
            rows.append((n, jitter, seed, a))
            where = f"theta {theta}, {n} across, jitter {jitter}, seed {seed}, L0 {spacing}"
            assert a["theta_area"] == pytest.approx(theta, abs=2.0), where
            if math.isnan(a["theta"]):
                assert a["rise"] < sessile.MIN_RISE and "thin drop" in a["theta_note"], where
                assert math.isnan(a["theta_left"]) and math.isnan(a["theta_right"])
            else:
                assert a["rise"] >= sessile.MIN_RISE and a["theta_note"] == ""
                assert a["theta"] == pytest.approx(theta, abs=2.0), where
                assert a["theta_left"] == pytest.approx(theta, abs=2.5), where
                assert a["theta_right"] == pytest.approx(theta, abs=2.5), where
                assert a["base_width"] == pytest.approx(n * spacing, rel=0.05), where
    refused = {n for n, _, _, a in rows if math.isnan(a["theta"])}
    if theta >= 60:
        assert not refused                  # tall enough at 40 particles across
    assert 200 not in refused               # 200 across: at least 17 layers even at 20 deg


def test_refusal_follows_the_height_above_the_skipped_layers():
    """The same 30 deg drop: refused at 40 and 60 across (the surface rises 2.4 and 5.0
    spacings above the 3 layers), measured at 90 and 120 across (9.1 and 13.1)."""
    got = {n: measure(30, n, 0.1, 7, 2.5e-5) for n in (40, 60, 90, 120)}
    assert math.isnan(got[40]["theta"]) and math.isnan(got[60]["theta"])
    assert got[90]["theta"] == pytest.approx(30, abs=2.0) and got[120]["theta"] == pytest.approx(30, abs=2.0)
    assert got[40]["rise"] < got[60]["rise"] < got[90]["rise"] < got[120]["rise"]


def test_a_thin_drop_gets_its_area_estimate_as_the_result_flagged(tmp_path, capsys):
    """30 deg, 1 mm base at 2.5e-5 m (40 across), jitter 0.15 L0: the circle read 23.1 deg,
    then it was refused with exit 2 (a sweep of wetting drops failed on it); now the circle is
    absent (NaN, with the reason) and the area/base angle, 30, is the result, flagged, exit 0."""
    frame = sessile_cap(30, 40, 2.5e-5, 0.15, 0)
    dump = make_sessile_run(tmp_path, [frame, sessile_cap(30, 40, 2.5e-5, 0.15, 1)])
    s = sessile.SessileContactAngle(dump, t_start=0.0).run().results.summary
    assert math.isnan(s["theta"]) and "thin drop" in s["theta_note"]
    assert s["angle"] == pytest.approx(30, abs=2.0) and s["angle"] == s["theta_area"]
    assert s["angle_method"].startswith("area/base") and "--skip-layers" in s["angle_method"]
    assert cli.main(["sessile", str(tmp_path), "--quiet", "--t-start", "0"]) == 0
    out = capsys.readouterr().out
    assert "by area/base (a thin drop" in out and "nan" not in out.split("wrote")[0]


def test_a_spreading_drop_reports_both_estimates_and_the_refused_frames(tmp_path):
    """Frames of one drop flattening from 70 deg (40 across) to 25 deg (74 across): both
    estimates per frame, the late thin frames without a circle angle, the summary over the
    measured ones."""
    angles = (70, 55, 40, 30, 25)
    area = None
    frames = []
    for k, th in enumerate(angles):       # the same area: the base widens as the drop flattens
        t = math.radians(th)
        f = (t - math.sin(t) * math.cos(t)) / math.sin(t) ** 2
        area = area or f * (20 * 2.5e-5) ** 2
        n = 2 * math.sqrt(area / f) / 2.5e-5
        frames.append(sessile_cap(th, n, 2.5e-5, 0.1, 10 + k))
    a = sessile.SessileContactAngle(make_sessile_run(tmp_path, frames), t_start=0.0).run()
    r, s = a.results, a.results.summary
    assert np.allclose(r.theta_area, angles, atol=2.0)
    measured = np.isfinite(r.theta)
    assert measured[:2].all() and not measured[-1]
    assert np.allclose(r.theta[measured], np.array(angles)[measured], atol=2.0)
    assert s["n_refused"] == int((~measured).sum()) and "thin drop" in s["theta_note"]
    assert s["theta_area"] == pytest.approx(np.mean(angles), abs=1.0)
    files = report.write(a, str(tmp_path / "out"))
    assert "area/base" in report.summary_line(a) and "without a circle" in report.summary_line(a)
    table = io.read_csv(files["angles"])
    assert {"theta_area", "base_width", "rise"} <= set(table)


def test_lower_skip_layers_give_a_circle_on_a_drop_the_default_refuses(tmp_path):
    frame = sessile_cap(30, 70, 2.5e-5, 0.1, 5)
    dump = make_sessile_run(tmp_path, [frame])
    assert math.isnan(measure(30, 70, 0.1, 5, 2.5e-5)["theta"])
    a = sessile.SessileContactAngle(dump, skip_layers=0).run()
    assert a.results.theta[0] == pytest.approx(30, abs=2.0) and a.results.summary["skip_layers"] == 0


def test_segment_relations():
    from pylib.core import surface
    for deg in (5, 20, 45, 90, 135, 170):
        t = math.radians(deg)
        R = 1.7
        area, a = R * R * (t - math.sin(t) * math.cos(t)), R * math.sin(t)
        assert surface.cap_angle_from_area(area, a) == pytest.approx(t, rel=1e-10)
        d = 0.3 * R * (1 - math.cos(t))                      # a section 30 % of the way up
        w = math.sqrt(R * R - (d + R * math.cos(t)) ** 2)
        assert surface.base_half_width(d, w, t) == pytest.approx(a, rel=1e-12)
    assert math.isnan(surface.cap_angle_from_area(0.0, 1.0))


def test_a_drop_thin_over_the_window_gets_its_area_estimate_though_it_landed_tall(tmp_path):
    """A wetting drop is tall as it lands and thin once spread: the frames before t_start have a
    circle, the window's have none.  The result is the window's area/base angle, flagged (it was
    None: a calibration sweep's 30, 19 and 16 deg drops at L0 = 5e-5 m had no angle)."""
    frames = [sessile_cap(70, 40, 2.5e-5, 0.1, 1), sessile_cap(70, 40, 2.5e-5, 0.1, 2)]
    t = math.radians(30)
    f = (t - math.sin(t) * math.cos(t)) / math.sin(t) ** 2
    area = (math.radians(70) - math.sin(math.radians(70)) * math.cos(math.radians(70))) / \
        math.sin(math.radians(70)) ** 2 * (20 * 2.5e-5) ** 2
    n = 2 * math.sqrt(area / f) / 2.5e-5
    frames += [sessile_cap(30, n, 2.5e-5, 0.1, 3 + k) for k in range(3)]
    a = sessile.SessileContactAngle(make_sessile_run(tmp_path, frames), t_start=0.002).run()
    s = a.results.summary
    assert np.isfinite(a.results.theta[:2]).all() and not np.isfinite(a.results.theta[2:]).any()
    assert s["angle"] == pytest.approx(30, abs=2.0) and s["angle"] == s["theta_area"]
    assert s["angle_method"].startswith("area/base")
