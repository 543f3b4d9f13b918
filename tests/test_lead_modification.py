"""Lead modifications in the transverse outline at height z (issue 9): crowning, end relief and
helix correction measured on the sections against their definitions.

A flank-normal offset d of an involute helicoid turns its transverse section by
d / (r_b cos(beta_b)) about the axis (two involutes of one base circle turned by dtheta are
r_b dtheta apart in the transverse plane, and the transverse and normal directions of the
base helix differ by beta_b), so d = r_b cos(beta_b) (theta_ref - theta) at one radius.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import gearcad
from gearcad.analysis.gear_data import flank_point_at_radius
from gearcad.errors import GearError


def _flank_angle(outline, radius: float, side: int) -> float:
    """Polar angle of tooth 0's flank (side +1: +y, -1: -y) at ``radius``: the crossing of the
    sampled outline with the circle nearest the tooth centre line on that side."""
    pts = outline.sample(1e-5)
    r = np.hypot(pts[:, 0], pts[:, 1])
    th = np.arctan2(pts[:, 1], pts[:, 0])
    nxt = np.roll(np.arange(len(pts)), -1)
    cross = np.nonzero((r - radius) * (r[nxt] - radius) < 0)[0]
    ang = [th[i] + (radius - r[i]) / (r[nxt[i]] - r[i]) * (th[nxt[i]] - th[i]) for i in cross]
    ang = [a for a in ang if side * a > 0 and abs(a) < math.pi / 8]
    return min(ang, key=abs)


@pytest.mark.parametrize("beta", [0.0, 20.0])
def test_crowning_depth_at_the_face_ends(beta):
    cb, b = 0.012, 24.0
    g = gearcad.Gear(teeth=24, module=2, helix_angle=beta, crowning=cb, face_width=b)
    s = g.spec
    beta_b = math.asin(math.sin(s.beta) * math.cos(s.alpha_n))
    k = s.base_diameter / 2 * math.cos(beta_b)
    r = s.pitch_diameter / 2
    mid = g.outline_at(0.0)
    for z, expected in ((b / 2, cb), (-b / 2, cb), (b / 4, cb / 4), (0.0, 0.0)):
        sec = g.outline_at(z)
        for side in (1, -1):
            d = k * side * (_flank_angle(mid, r, side) - _flank_angle(sec, r, side))
            assert d == pytest.approx(expected, abs=2e-7)
    # mid-face is the unmodified gear
    assert mid.area() == pytest.approx(gearcad.Gear(teeth=24, module=2, helix_angle=beta,
                                                    face_width=b).outline.area(), rel=1e-12)


def test_end_relief_and_helix_correction():
    b = 20.0
    g = gearcad.Gear(teeth=30, module=1.5, end_relief=0.01, end_relief_length=4,
                     helix_correction=0.008, face_width=b)
    s = g.spec
    k = s.base_diameter / 2
    r = s.pitch_diameter / 2
    ref = gearcad.Gear(teeth=30, module=1.5, face_width=b).outline
    for z in (-10.0, -8.0, -7.0, 0.0, 9.0, 10.0):
        sec = g.outline_at(z)
        relief = 0.01 * max(abs(z) - 6.0, 0.0) / 4.0
        turn = 0.008 * z / b
        up = k * (_flank_angle(sec, r, 1) - _flank_angle(ref, r, 1))
        down = k * (_flank_angle(sec, r, -1) - _flank_angle(ref, r, -1))
        assert up == pytest.approx(-relief + turn, abs=2e-7)
        assert down == pytest.approx(relief + turn, abs=2e-7)


def test_lead_modification_bad_input_and_cli(tmp_path):
    with pytest.raises(GearError) as e:
        gearcad.Gear(teeth=20, module=2, crowning=0.6)
    assert e.value.parameter == "crowning"
    with pytest.raises(GearError) as e:
        gearcad.Gear(teeth=20, module=2, end_relief=0.01, end_relief_length=30, face_width=20)
    assert e.value.parameter == "end_relief_length"
    with pytest.raises(GearError) as e:
        gearcad.Gear(teeth=20, module=2, crowning=0.01, face_width=20).outline_at(11)
    assert e.value.parameter == "at_z"
    import subprocess
    import sys
    out = tmp_path / "z.csv"
    subprocess.run([sys.executable, "-m", "gearcad", "outline", "--teeth", "20", "--module", "2",
                    "--face-width", "20", "--crowning", "0.01", "--at-z", "10", "-o", str(out)],
                   check=True, capture_output=True)
    pts = np.loadtxt(out, delimiter=",", skiprows=1)
    g = gearcad.Gear(teeth=20, module=2, face_width=20, crowning=0.01)
    assert len(pts) == len(g.outline_at(10).sample(0.001))


def test_internal_crowning_thins_the_ring_teeth():
    g = gearcad.Gear(teeth=60, module=1, internal=True, crowning=0.01, face_width=10)
    s = g.spec
    r = s.pitch_diameter / 2
    mid, end = g.outline_at(0.0), g.outline_at(5.0)
    d = s.base_diameter / 2 * (_flank_angle(mid, r, 1) - _flank_angle(end, r, 1))
    assert d == pytest.approx(0.01, abs=2e-7)
    assert flank_point_at_radius(s.flank, r) is not None


@pytest.mark.parametrize("gap", [0.0, 4.0])
def test_herringbone_halves_are_crowned_over_their_own_width(gap):
    """Each half of a double helical gear is a helical gear of width (b - gap) / 2: C_beta at
    both of its ends, none at its middle (parabolic crowning, ISO 21771 C_beta), measured as
    the flank's turn at the pitch circle times r_b cos(beta_b); the gap has no teeth."""
    cb, b = 0.01, 24.0
    g = gearcad.Gear(teeth=24, module=2, helix_angle=25, crowning=cb, face_width=b,
                     herringbone=True, herringbone_gap=gap)
    s = g.spec
    beta_b = math.asin(math.sin(s.beta) * math.cos(s.alpha_n))
    k = s.base_diameter / 2 * math.cos(beta_b)
    r = s.pitch_diameter / 2
    ref = gearcad.Gear(teeth=24, module=2, helix_angle=25, face_width=b).outline
    half = (b - gap) / 2
    for z, expected in ((-b / 2, cb), (-b / 2 + half / 2, 0.0), (-gap / 2, cb),
                        (gap / 2, cb), (b / 2 - half / 4, cb / 4), (b / 2, cb)):
        sec = g.outline_at(z)
        for side in (1, -1):
            d = k * side * (_flank_angle(ref, r, side) - _flank_angle(sec, r, side))
            assert d == pytest.approx(expected, abs=2e-7), (z, side)
    if gap:
        with pytest.raises(GearError) as e:
            g.outline_at(0.0)
        assert e.value.parameter == "at_z"


def test_outline_cli_at_z_of_a_herringbone(tmp_path):
    """gearcad outline --herringbone --at-z: at the upper half's apex (z = gap / 2) the flanks
    sit C_beta into the tooth (parabolic crowning of the half), the same flank turn the
    Python API measures; inside the gap it exits 2."""
    import subprocess
    import sys

    cb, b, gap = 0.01, 20.0, 4.0
    base = [sys.executable, "-m", "gearcad", "outline", "--teeth", "30", "--module", "2",
            "--helix-angle", "20", "--face-width", str(b), "--crowning", str(cb),
            "--herringbone", "--herringbone-gap", str(gap)]
    out = tmp_path / "apex.csv"
    subprocess.run(base + ["--at-z", str(gap / 2), "--tolerance", "0.00001", "-o", str(out)],
                   check=True, capture_output=True)
    pts = np.loadtxt(out, delimiter=",", skiprows=1)
    g = gearcad.Gear(30, 2, helix_angle=20, face_width=b)
    s = g.spec
    beta_b = math.asin(math.sin(s.beta) * math.cos(s.alpha_n))
    k = s.base_diameter / 2 * math.cos(beta_b)
    r = s.pitch_diameter / 2

    class Sampled:  # the CSV polygon where _flank_angle expects an outline
        def sample(self, _tol):
            return pts

    for side in (1, -1):
        d = k * side * (_flank_angle(g.outline, r, side) - _flank_angle(Sampled(), r, side))
        assert d == pytest.approx(cb, abs=2e-5)  # the chords sag <= 0.01 um
    bad = subprocess.run(base + ["--at-z", "0", "-o", str(tmp_path / "gap.csv")],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "herringbone gap" in bad.stderr
